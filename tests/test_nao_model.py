"""The NAO model (urdf/nao.urdf) and robosoccer.sim.nao: table agreement, mass, height, servos, standing."""

from __future__ import annotations

import importlib.util
import math
import sys
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from robosoccer.sim import nao as nao_module
from robosoccer.sim.joints import ACTUATED_JOINTS, JOINTS, STAND_POSE, STAND_POSE_ARRAY, action_to_pose, pose_to_action
from robosoccer.sim.nao import URDF_PATH, Nao
from robosoccer.sim.world import PHYSICS_HZ, World

REPO = Path(__file__).resolve().parents[1]
ACTUATED_INDEX = {name: i for i, name in enumerate(ACTUATED_JOINTS)}
LOWER = np.array([next(s.lower_rad for s in JOINTS if s.name == n) for n in ACTUATED_JOINTS])
UPPER = np.array([next(s.upper_rad for s in JOINTS if s.name == n) for n in ACTUATED_JOINTS])


class Scene:
    """A world with a static ground plane, for placing robots on."""

    def __init__(self) -> None:
        self.world = World()
        self.client = self.world.client
        plane = self.client.createCollisionShape(p.GEOM_PLANE)
        self.ground_id = self.client.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=plane)
        self.client.changeDynamics(self.ground_id, -1, lateralFriction=1.0)

    def robot(self, x: float = 0.0, yaw: float = 0.0) -> Nao:
        return Nao(self.client, self.ground_id, position=(x, 0.0, 0.0), yaw_rad=yaw)

    def run(self, seconds: float) -> None:
        for _ in range(round(seconds * PHYSICS_HZ)):
            self.world.step()


@pytest.fixture
def scene() -> Iterator[Scene]:
    s = Scene()
    yield s
    s.world.close()


def straight_pose() -> np.ndarray:
    """All joints at zero (legs straight, arms forward), clipped into the ranges that exclude zero."""
    return np.clip(np.zeros(len(ACTUATED_JOINTS)), LOWER, UPPER)


def squat_pose(knee_rad: float) -> np.ndarray:
    q = np.array(STAND_POSE_ARRAY)
    for side in "LR":
        q[ACTUATED_INDEX[f"{side}KneePitch"]] = knee_rad
        q[ACTUATED_INDEX[f"{side}HipPitch"]] = -knee_rad / 2
        q[ACTUATED_INDEX[f"{side}AnklePitch"]] = -knee_rad / 2
    return q


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise hull of 2-D points (Andrew's monotone chain)."""
    pts = sorted(map(tuple, points))

    def cross(o: tuple, a: tuple, b: tuple) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple] = []
    upper: list[tuple] = []
    for pt in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], pt) <= 0:
            lower.pop()
        lower.append(pt)
    for pt in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], pt) <= 0:
            upper.pop()
        upper.append(pt)
    return np.array(lower[:-1] + upper[:-1])


def inside_margin_m(hull: np.ndarray, point: np.ndarray) -> float:
    """Smallest distance from point to the hull's edges, negative when outside."""
    margins = []
    for a, b in zip(hull, np.roll(hull, -1, axis=0), strict=True):
        edge = b - a
        normal = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)  # inward for a CCW hull
        margins.append(float((point - a) @ normal))
    return min(margins)


def sole_corners_xy(robot: Nao) -> np.ndarray:
    """World x, y of the bottom corners of both sole boxes."""
    corners = []
    for foot, _, local in robot._foot_boxes:
        pos, orn = robot.client.getLinkState(robot.body_id, foot, computeForwardKinematics=1)[:2]
        rot = np.array(robot.client.getMatrixFromQuaternion(orn)).reshape(3, 3)
        world = np.array(pos) + local @ rot.T
        lowest = world[np.argsort(world[:, 2])[:4]]
        corners.extend(lowest[:, :2])
    return np.array(corners)


# ---------------------------------------------------------------- the URDF agrees with the table


def test_generator_output_is_committed() -> None:
    """urdf/nao.urdf is exactly what scripts/make_nao_urdf.py writes."""
    spec = importlib.util.spec_from_file_location("make_nao_urdf", REPO / "scripts" / "make_nao_urdf.py")
    assert spec is not None and spec.loader is not None
    generator = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = generator  # dataclasses look their module up while the file executes
    try:
        spec.loader.exec_module(generator)
        assert generator.nao_urdf() == URDF_PATH.read_text(encoding="utf-8")
    finally:
        del sys.modules[spec.name]


def test_urdf_joints_match_table_in_xml() -> None:
    root = ET.parse(URDF_PATH).getroot()
    joints = root.findall("joint")
    assert [j.get("name") for j in joints] == [s.name for s in JOINTS]
    for element, spec in zip(joints, JOINTS, strict=True):
        assert element.get("type") == "revolute", spec.name
        limit = element.find("limit")
        assert limit is not None, spec.name
        assert float(limit.get("lower")) == spec.lower_rad, spec.name
        assert float(limit.get("upper")) == spec.upper_rad, spec.name
        assert float(limit.get("effort")) == spec.effort_nm, spec.name
        assert float(limit.get("velocity")) == spec.velocity_radps, spec.name


def test_urdf_joints_match_table_in_pybullet(scene: Scene) -> None:
    robot = scene.robot()
    assert scene.client.getNumJoints(robot.body_id) == len(JOINTS) == 26
    for spec in JOINTS:
        info = scene.client.getJointInfo(robot.body_id, robot.joint_index(spec.name))
        assert info[1].decode() == spec.name
        assert info[2] == p.JOINT_REVOLUTE
        assert info[8:12] == pytest.approx(
            (spec.lower_rad, spec.upper_rad, spec.effort_nm, spec.velocity_radps), abs=1e-12
        )


def test_hip_yaw_pitch_axes_are_tilted_45_degrees_and_mirrored() -> None:
    root = ET.parse(URDF_PATH).getroot()
    axes = {j.get("name"): np.array(j.find("axis").get("xyz").split(), float) for j in root.findall("joint")}
    half = math.sqrt(0.5)
    assert axes["LHipYawPitch"] == pytest.approx([0.0, half, -half], abs=1e-5)
    assert axes["RHipYawPitch"] == pytest.approx([0.0, half, half], abs=1e-5)


def test_model_is_primitives_with_positive_inertias() -> None:
    root = ET.parse(URDF_PATH).getroot()
    for link in root.findall("link"):
        for geometry in link.iter("geometry"):
            assert [child.tag for child in geometry] in (["box"], ["cylinder"], ["sphere"]), link.get("name")
        inertia = link.find("inertial/inertia")
        assert inertia is not None, link.get("name")
        assert all(float(inertia.get(k)) > 0.0 for k in ("ixx", "iyy", "izz")), link.get("name")
        assert float(link.find("inertial/mass").get("value")) > 0.0, link.get("name")


def test_actuated_joints_and_stand_pose() -> None:
    assert len(ACTUATED_JOINTS) == 25
    assert "RHipYawPitch" not in ACTUATED_JOINTS
    assert list(ACTUATED_JOINTS) == [s.name for s in JOINTS if s.name != "RHipYawPitch"]
    assert set(STAND_POSE) == set(ACTUATED_JOINTS)
    assert STAND_POSE_ARRAY.shape == (25,)
    assert np.all(STAND_POSE_ARRAY >= LOWER) and np.all(STAND_POSE_ARRAY <= UPPER)


def test_action_pose_mapping() -> None:
    assert action_to_pose(-np.ones(25)) == pytest.approx(LOWER)
    assert action_to_pose(np.ones(25)) == pytest.approx(UPPER)
    assert action_to_pose(np.zeros(25)) == pytest.approx((LOWER + UPPER) / 2)
    action = pose_to_action(STAND_POSE_ARRAY)
    assert action.dtype == np.float32 and np.all(np.abs(action) <= 1.0)
    assert action_to_pose(action) == pytest.approx(STAND_POSE_ARRAY, abs=1e-5)
    with pytest.raises(ValueError, match=r"shape \(3,\), expected \(25,\)"):
        action_to_pose(np.zeros(3))


# ---------------------------------------------------------------- mass and size


def test_total_mass(scene: Scene) -> None:
    robot = scene.robot()
    masses = [scene.client.getDynamicsInfo(robot.body_id, j)[0] for j in range(-1, len(JOINTS))]
    assert 5.2 <= sum(masses) <= 5.5
    assert robot.total_mass_kg == pytest.approx(sum(masses))


def test_standing_height_with_straight_legs(scene: Scene) -> None:
    robot = scene.robot()
    robot.reset((0.0, 0.0, 0.0), 0.0, straight_pose())
    boxes = [scene.client.getAABB(robot.body_id, j) for j in range(-1, len(JOINTS))]
    height = max(b[1][2] for b in boxes) - min(b[0][2] for b in boxes)
    assert 0.55 <= height <= 0.59
    # the soles are the lowest points and reset() placed them on the floor
    assert min(b[0][2] for b in boxes) == pytest.approx(nao_module.RESET_SOLE_CLEARANCE_M, abs=1e-4)


# ---------------------------------------------------------------- servos


def test_set_targets_rejects_wrong_shape(scene: Scene) -> None:
    robot = scene.robot()
    with pytest.raises(ValueError, match=r"targets_rad has shape \(26,\), expected \(25,\)"):
        robot.set_targets(np.zeros(26))


def test_hip_yaw_pitch_joints_move_together(scene: Scene) -> None:
    robot = scene.robot()
    target = np.array(STAND_POSE_ARRAY)
    target[ACTUATED_INDEX["LHipYawPitch"]] = -0.3
    robot.set_targets(target)
    left, right = robot.joint_index("LHipYawPitch"), robot.joint_index("RHipYawPitch")
    for _ in range(PHYSICS_HZ // 2):
        scene.world.step()
        q_left = scene.client.getJointState(robot.body_id, left)[0]
        q_right = scene.client.getJointState(robot.body_id, right)[0]
        assert q_left == pytest.approx(q_right, abs=0.02)
    assert q_left == pytest.approx(-0.3, abs=0.02)
    assert q_right == pytest.approx(-0.3, abs=0.02)


def hang(robot: Nao, pose: np.ndarray) -> int:
    """Reset into pose and hold the torso where it is with a fixed constraint (servo tests only)."""
    robot.reset((0.0, 0.0, 0.3), 0.0, pose)
    com_position, com_orientation = robot.client.getBasePositionAndOrientation(robot.body_id)
    return robot.client.createConstraint(
        robot.body_id,
        -1,
        -1,
        -1,
        p.JOINT_FIXED,
        [0, 0, 0],
        [0, 0, 0],
        com_position,
        childFrameOrientation=com_orientation,
    )


def test_velocity_limits_are_enforced(scene: Scene) -> None:
    """Each joint in turn jumps across its whole range: it moves at its servo's speed limit, not faster.

    The robot hangs from a fixed constraint for this test only, so the legs swing freely and the check
    is about the servos; standing is tested without any constraint below.
    """
    robot = scene.robot()
    limits = np.array([next(s.velocity_radps for s in JOINTS if s.name == n) for n in ACTUATED_JOINTS])
    far_end = np.where(STAND_POSE_ARRAY > (LOWER + UPPER) / 2, LOWER, UPPER)
    other_end = np.where(far_end == LOWER, UPPER, LOWER)
    for k, name in enumerate(ACTUATED_JOINTS):
        start, target = np.array(STAND_POSE_ARRAY), np.array(STAND_POSE_ARRAY)
        start[k], target[k] = far_end[k], other_end[k]
        constraint = hang(robot, start)
        robot.set_targets(target)
        peak = 0.0
        for _ in range(PHYSICS_HZ * 2 // 5):
            scene.world.step()
            peak = max(peak, abs(robot.joint_velocities()[k]))
        assert peak <= limits[k] * 1.03, (name, peak, limits[k])
        assert peak >= limits[k] * 0.95, (name, peak, limits[k])  # really driven at the limit
        scene.client.removeConstraint(constraint)


def test_velocity_limits_hold_roughly_when_every_joint_jumps_at_once(scene: Scene) -> None:
    """All 25 joints jump at once: the arm's distal joints' reaction can push a saturated shoulder servo a
    few per cent past its speed (measured 5 %), nothing more."""
    robot = scene.robot()
    limits = np.array([next(s.velocity_radps for s in JOINTS if s.name == n) for n in ACTUATED_JOINTS])
    start = np.where(STAND_POSE_ARRAY > (LOWER + UPPER) / 2, LOWER, UPPER)
    target = np.where(start == LOWER, UPPER, LOWER)
    hang(robot, start)
    robot.set_targets(target)
    peak = np.zeros(25)
    for _ in range(PHYSICS_HZ):
        scene.world.step()
        peak = np.maximum(peak, np.abs(robot.joint_velocities()))
    assert np.all(peak <= limits * 1.08), dict(zip(ACTUATED_JOINTS, (peak / limits).round(3), strict=True))
    assert robot.joint_positions() == pytest.approx(target, abs=0.05)


# ---------------------------------------------------------------- standing on the full dynamics


def test_two_robots_stand_for_ten_seconds(scene: Scene) -> None:
    robots = [scene.robot(x=-1.0, yaw=0.0), scene.robot(x=1.0, yaw=math.pi)]
    starts = [r.torso_position() for r in robots]
    max_tilt = [0.0, 0.0]
    for _ in range(10 * PHYSICS_HZ):
        scene.world.step()
        max_tilt = [max(m, r.torso_tilt_rad()) for m, r in zip(max_tilt, robots, strict=True)]
    for robot, start, tilt in zip(robots, starts, max_tilt, strict=True):
        assert tilt < math.radians(5.0)
        assert not robot.is_fallen()
        assert robot.foot_contacts() == (True, True)
        assert np.linalg.norm(robot.torso_position()[:2] - start[:2]) < 0.01  # no creeping
    assert robots[0].torso_rpy()[2] == pytest.approx(0.0, abs=0.02)
    assert abs(robots[1].torso_rpy()[2]) == pytest.approx(math.pi, abs=0.02)


def test_quick_squat_does_not_topple(scene: Scene) -> None:
    """Squat from the ready pose within 0.5 s (targets ramped at 60 Hz), hold, stand up again."""
    robot = scene.robot()
    scene.run(0.5)
    control_steps = PHYSICS_HZ // 60
    start, deep = np.array(STAND_POSE_ARRAY), squat_pose(1.4)
    ramp = [start + (deep - start) * min(1.0, (k + 1) / 30) for k in range(60)]
    ramp += [deep + (start - deep) * min(1.0, (k + 1) / 30) for k in range(60)]
    max_tilt = 0.0
    for q in ramp:
        robot.set_targets(q)
        for _ in range(control_steps):
            scene.world.step()
            max_tilt = max(max_tilt, robot.torso_tilt_rad())
    assert max_tilt < math.radians(5.0)
    assert robot.joint_positions() == pytest.approx(STAND_POSE_ARRAY, abs=0.02)
    assert robot.foot_contacts() == (True, True)


def test_reset_reuses_the_body(scene: Scene) -> None:
    robot = scene.robot()
    bodies = scene.client.getNumBodies()
    for k in range(30):
        scene.run(0.05)
        robot.reset((0.1 * k, -0.2, 0.0), 0.1 * k, straight_pose() if k % 2 == 0 else None)
    assert scene.client.getNumBodies() == bodies
    positions, velocities = robot.read_joints()
    assert positions == pytest.approx(np.array(STAND_POSE_ARRAY), abs=1e-9)
    assert velocities == pytest.approx(np.zeros(25), abs=1e-12)
    assert robot.torso_position()[:2] == pytest.approx([2.9, -0.2], abs=1e-6)
    assert robot.torso_rpy()[2] == pytest.approx(2.9, abs=1e-6)
    assert robot._lowest_sole_z() == pytest.approx(nao_module.RESET_SOLE_CLEARANCE_M, abs=1e-6)


def test_centre_of_mass_and_zmp_inside_support_polygon(scene: Scene) -> None:
    robot = scene.robot(x=0.3, yaw=0.5)
    scene.run(2.0)
    hull = convex_hull(sole_corners_xy(robot))
    com = robot.centre_of_mass()
    zmp = robot.zmp()
    assert zmp is not None
    assert inside_margin_m(hull, com[:2]) > 0.02
    assert inside_margin_m(hull, zmp) > 0.02
    assert zmp == pytest.approx(com[:2], abs=0.01)  # standing still: the ZMP is under the CoM
    assert 0.2 < com[2] < 0.35


def test_imu_reads_gravity_when_standing(scene: Scene) -> None:
    robot = scene.robot()
    scene.run(1.0)
    dt = 4 / PHYSICS_HZ
    robot.imu_acceleration(dt)
    for _ in range(4):
        scene.world.step()
    assert robot.imu_acceleration(dt) == pytest.approx([0.0, 0.0, 9.81], abs=0.2)
    assert robot.torso_linear_velocity() == pytest.approx(np.zeros(3), abs=0.01)
    assert robot.torso_angular_velocity() == pytest.approx(np.zeros(3), abs=0.05)


def test_link_index_names_the_links(scene: Scene) -> None:
    robot = scene.robot()
    assert robot.link_index("torso") == -1
    assert robot.link_index("l_foot") != robot.link_index("r_foot")
    with pytest.raises(KeyError, match="no link 'toe'"):
        robot.link_index("toe")


def test_robots_collide_with_each_other_and_the_ground_but_not_with_themselves(scene: Scene) -> None:
    """Each robot's links share a collision group its mask leaves out (so the broadphase does not pair a
    robot's own links); every other pair must still collide: three robots 0.1 m apart overlap, and
    each touches its neighbours and the ground."""
    robots = [scene.robot() for _ in range(3)]
    for k, robot in enumerate(robots):
        robot.reset((0.1 * k, 0.0, 0.0), 0.0)  # standing on the ground, 0.1 m apart

    def touching(a: int, b: int) -> bool:
        return len(scene.client.getContactPoints(bodyA=a, bodyB=b)) > 0

    scene.world.step()
    ids = [r.body_id for r in robots]
    assert touching(ids[0], ids[1]) and touching(ids[1], ids[2])
    assert all(touching(i, i) is False for i in ids)
    assert all(touching(i, scene.ground_id) for i in ids)


def test_a_world_holds_as_many_robots_as_it_has_collision_group_bits(scene: Scene) -> None:
    for _ in range(nao_module.MAX_ROBOTS_PER_WORLD):
        scene.robot()
    with pytest.raises(ValueError, match=f"at most {nao_module.MAX_ROBOTS_PER_WORLD} NAOs"):
        scene.robot()
