"""A replay as one self-contained interactive HTML page, drawn with plotly (its JavaScript embedded, so
the page needs no network): the penalty area in 3D, the robots as stick figures (links joined to their
parents, in the team colours), the ball, a timeline slider with play and pause, and beside the scene
the latest decision of each agent and the score at that moment.
"""

from __future__ import annotations

from pathlib import Path

from robosoccer.replay.format import Replay
from robosoccer.replay.viewer import FrameRef, frames_to_show, overlay_text, show
from robosoccer.sim.field import (
    GOAL_AREA_LENGTH_M,
    GOAL_AREA_WIDTH_M,
    GOAL_DEPTH_M,
    GOAL_INNER_HEIGHT_M,
    GOAL_INNER_WIDTH_M,
    GOAL_LINE_X_M,
    PENALTY_AREA_LENGTH_M,
    PENALTY_AREA_WIDTH_M,
)
from robosoccer.sim.scene import KEEPER, STRIKER, TEAM_COLOURS

VIEW_X_M = (GOAL_LINE_X_M - GOAL_DEPTH_M - 0.1, GOAL_LINE_X_M + 2.2)
VIEW_Y_M = (-PENALTY_AREA_WIDTH_M / 2, PENALTY_AREA_WIDTH_M / 2)


def _hex(rgba) -> str:
    return "#" + "".join(f"{round(255 * c):02x}" for c in rgba[:3])


def _skeleton_edges(client, body_id: int) -> list[tuple[int, int]]:
    """(parent, child) link pairs; -1 is the base."""
    return [(int(client.getJointInfo(body_id, j)[16]), j) for j in range(client.getNumJoints(body_id))]


def _skeleton(client, body_id: int, edges) -> tuple[list, list, list]:
    base = client.getBasePositionAndOrientation(body_id)[0]
    links = client.getLinkStates(body_id, list(range(client.getNumJoints(body_id))), computeForwardKinematics=1)
    position = {-1: base, **{j: state[4] for j, state in enumerate(links)}}
    xs, ys, zs = [], [], []
    for parent, child in edges:
        for point in (position[parent], position[child]):
            xs.append(round(point[0], 4))
            ys.append(round(point[1], 4))
            zs.append(round(point[2], 4))
        xs.append(None)
        ys.append(None)
        zs.append(None)
    return xs, ys, zs


def _field_traces(go) -> list:
    """The static scene: grass, the lines near the goal, the goal frame."""
    x0, x1 = VIEW_X_M
    y0, y1 = VIEW_Y_M
    traces = [
        go.Mesh3d(
            x=[x0, x1, x1, x0],
            y=[y0, y0, y1, y1],
            z=[0, 0, 0, 0],
            i=[0, 0],
            j=[1, 2],
            k=[2, 3],
            color="#2e7d32",
            opacity=1.0,
            hoverinfo="skip",
            name="grass",
            showlegend=False,
        )
    ]
    line = GOAL_LINE_X_M
    lines: list[tuple[tuple[float, ...], tuple[float, ...]]] = [((line, line), (y0, y1))]
    for length, width in ((PENALTY_AREA_LENGTH_M, PENALTY_AREA_WIDTH_M), (GOAL_AREA_LENGTH_M, GOAL_AREA_WIDTH_M)):
        half = width / 2
        lines.append(((line, line + length, line + length, line), (-half, -half, half, half)))
    for xs, ys in lines:
        traces.append(
            go.Scatter3d(
                x=xs,
                y=ys,
                z=[0.002] * len(xs),
                mode="lines",
                line={"color": "white", "width": 4},
                hoverinfo="skip",
                showlegend=False,
            )
        )
    half, height, back = GOAL_INNER_WIDTH_M / 2, GOAL_INNER_HEIGHT_M, line - GOAL_DEPTH_M
    frame_x = [line, line, line, line, None, line, back, back, line, None, line, back, back, line]
    frame_y = [-half, -half, half, half, None, -half, -half, -half, -half, None, half, half, half, half]
    frame_z = [0, height, height, 0, None, height, height, 0, 0, None, height, height, 0, 0]
    traces.append(
        go.Scatter3d(
            x=frame_x,
            y=frame_y,
            z=frame_z,
            mode="lines",
            line={"color": "#eeeeee", "width": 8},
            hoverinfo="skip",
            name="goal",
            showlegend=False,
        )
    )
    return traces


def _decisions_text(ref: FrameRef) -> str:
    """The latest decision of each agent at or before the frame, as HTML lines."""
    lines = []
    for agent in (STRIKER, KEEPER):
        made = [d for d in ref.duel.decisions if d["agent"] == agent and d["frame"] <= ref.frame]
        if not made:
            lines.append(f"<b>{agent}</b>: no decision yet")
            continue
        latest = made[-1]["decision"]
        parts = []
        for key, value in latest.items():
            if isinstance(value, float):
                value = f"{value:.3g}"
            elif isinstance(value, list):
                value = "[" + ", ".join(f"{v:.2f}" if isinstance(v, float) else str(v) for v in value[:10]) + "]"
            parts.append(f"{key}: {value}")
        lines.append(f"<b>{agent}</b> (frame {made[-1]['frame']}):<br>" + "<br>".join(parts))
    return "<br><br>".join(lines)


def export_html(replay: Replay, out: str | Path, fps: float = 10.0, progress: bool = False) -> Path:
    """Write the page; returns its path."""
    import os

    import plotly.graph_objects as go
    from tqdm import tqdm

    from robosoccer.sim.scene import PenaltyScene

    out = Path(out)
    refs = list(frames_to_show(replay, fps))
    scene = PenaltyScene()
    client = scene.client
    bodies = {agent: scene.robots[agent].body_id for agent in (STRIKER, KEEPER)}
    edges = {agent: _skeleton_edges(client, body) for agent, body in bodies.items()}
    frames = []
    try:
        for i, ref in enumerate(tqdm(refs, desc="html", unit="frame", disable=not progress)):
            show(scene, ref)
            data = []
            for agent, body in bodies.items():
                xs, ys, zs = _skeleton(client, body, edges[agent])
                data.append(
                    go.Scatter3d(
                        x=xs,
                        y=ys,
                        z=zs,
                        mode="lines+markers",
                        name=agent,
                        line={"color": _hex(TEAM_COLOURS[agent]), "width": 7},
                        marker={"size": 2.5, "color": _hex(TEAM_COLOURS[agent])},
                    )
                )
            ball = ref.duel.arrays["ball"][ref.frame]
            data.append(
                go.Scatter3d(
                    x=[ball[0]],
                    y=[ball[1]],
                    z=[ball[2]],
                    mode="markers",
                    name="ball",
                    marker={"size": 7, "color": "#ff7f0e"},
                )
            )
            caption = "<br>".join(overlay_text(replay, ref)) + "<br><br>" + _decisions_text(ref)
            frames.append(
                go.Frame(
                    data=data,
                    name=str(i),
                    traces=[0, 1, 2],
                    layout={
                        "annotations": [
                            {
                                "text": caption,
                                "x": 1.0,
                                "y": 0.98,
                                "xref": "paper",
                                "yref": "paper",
                                "xanchor": "left",
                                "yanchor": "top",
                                "showarrow": False,
                                "align": "left",
                                "font": {"size": 12},
                            }
                        ]
                    },
                )
            )
    finally:
        scene.close()
    figure = go.Figure(data=[*frames[0].data, *_field_traces(go)], frames=frames)
    duration = round(1000 / fps)
    play = {
        "args": [
            None,
            {"frame": {"duration": duration, "redraw": True}, "fromcurrent": True, "transition": {"duration": 0}},
        ],
        "label": "play",
        "method": "animate",
    }
    pause = {
        "args": [[None], {"frame": {"duration": 0, "redraw": False}, "mode": "immediate"}],
        "label": "pause",
        "method": "animate",
    }
    steps = [
        {
            "args": [[str(i)], {"frame": {"duration": 0, "redraw": True}, "mode": "immediate"}],
            "label": f"{float(ref.duel.arrays['time_s'][ref.frame]):.1f}",
            "method": "animate",
        }
        for i, ref in enumerate(refs)
    ]
    figure.update_layout(
        title=f"robosoccer replay: {Path(replay.path).name}",
        width=1150,
        height=720,
        margin={"l": 0, "r": 330, "t": 40, "b": 0},
        annotations=frames[0].layout.annotations,
        scene={
            "xaxis": {"range": list(VIEW_X_M), "title": "x (m)"},
            "yaxis": {"range": list(VIEW_Y_M), "title": "y (m)"},
            "zaxis": {"range": [0, 1.2], "title": "z (m)"},
            "aspectmode": "manual",
            "aspectratio": {"x": (VIEW_X_M[1] - VIEW_X_M[0]) / 2, "y": (VIEW_Y_M[1] - VIEW_Y_M[0]) / 2, "z": 0.6},
            "camera": {"eye": {"x": 1.1, "y": 0.9, "z": 0.55}, "center": {"x": -0.1, "y": 0, "z": -0.2}},
        },
        updatemenus=[
            {
                "type": "buttons",
                "buttons": [play, pause],
                "x": 0.02,
                "y": 0.02,
                "xanchor": "left",
                "yanchor": "bottom",
                "direction": "left",
            }
        ],
        sliders=[{"steps": steps, "x": 0.15, "len": 0.8, "y": 0.02, "currentvalue": {"prefix": "t (s) "}}],
        legend={"x": 0.02, "y": 0.95},
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    temporary = out.with_name(out.name + ".part")
    figure.write_html(temporary, include_plotlyjs=True, full_html=True, auto_play=False)
    os.replace(temporary, out)
    return out
