"""``robosoccer selfplay``: alternating self-play of a learning striker and a learning keeper, with a league.

The run directory (``--out``) holds, as it goes:
- ``config.yaml``: the run's config; rerunning with the same config resumes, another config is refused.
- ``state.json``: where the run is (phase, batch, duels done), the league with its ratings, the learners'
  current files and the row counts of the CSVs; rewritten atomically after every batch of duels (the
  checkpoint). ``learners/``: the two learners as of that checkpoint (files named by checkpoint number,
  so a crash between writes never mixes two checkpoints).
- ``league/``: every member's checkpoint (``striker-3.npz`` and its JSON card, ...).
- ``episodes.csv`` (every training duel), ``evaluations.csv`` (every evaluation duel),
  ``ratings.csv`` (every member's rating after each phase), ``validations.csv`` (every validation
  duel, with ``validation_duels``), ``tensorboard/`` (the same as scalars).
- At the end: ``league.md`` (the table), ``league.png``, ``ratings.png`` and with ``final_eval_duels``
  ``final_evaluation.md``.

Keeping the best (``validation_duels`` > 0): every checkpoint of a role, the start included, plays
the same held-out validation duels against the other role's baselines and its start; its win rate
there is its validation score. A phase whose checkpoint scores below its role's best earlier one still
joins the league, but the learner falls back to the best and trains on from it, and the other role
meets the best as its newest opponent. The final evaluation plays the best of each role and the starts.

Resuming (after Ctrl-C, which lets the batch in play finish and checkpoints, or a kill) starts at
the batch after the last checkpoint; rows written after it are dropped and played again. Every
duel's seed and every opponent draw derive from the config's seed, the phase and the batch, and the
learner is frozen within a batch, so a resumed run, or one on more workers or on Ray, produces the
same league, byte for byte in its CSVs.

The learners are self-play's adapters (``loop.BatchLearner``, robosoccer/train/learners.py): frozen
copies play in the backend's workers, the learner takes their updates; ``state.json``, the config, the
CSVs and TensorBoard are kept by robosoccer/train/selfplay_files.py.
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robosoccer.agents.keeper_dqn import DQNKeeper
from robosoccer.agents.keeper_learned import LearnedKeeper
from robosoccer.agents.keeper_q import QKeeper
from robosoccer.agents.registry import POLICIES
from robosoccer.agents.striker_q import QStriker
from robosoccer.config import QLearnerConfig, SelfPlayConfig
from robosoccer.files import POLICY_DIR, write_atomically
from robosoccer.train.backends import LocalBackend, RayBackend
from robosoccer.train.duel_jobs import SUFFIX, DuelJob, close_envs, learner_spec, run_duel_job
from robosoccer.train.league import ROLES, League, Member, pfsp_weights, weighted_index
from robosoccer.train.learners import BATCH_LEARNERS, batch_learner
from robosoccer.train.loop import BatchLearner
from robosoccer.train.runs import RunDirError, one_run_at_a_time, stop_on_sigint
from robosoccer.train.selfplay_best import keep_best, log_validation
from robosoccer.train.selfplay_files import Logs, RunState, claim_run_dir

OTHER = {"striker": "keeper", "keeper": "striker"}


@dataclass
class SelfPlaySummary:
    run_dir: Path
    phases_done: int
    duels_done: int
    league: League
    interrupted: bool = False
    figures: list[Path] = field(default_factory=list)


def role_of_phase(config: SelfPlayConfig, phase: int) -> str:
    return config.first_role if phase % 2 == 0 else OTHER[config.first_role]


def learner_kind(config: SelfPlayConfig, role: str) -> str:
    return config.striker.learner if role == "striker" else config.keeper.learner


def _duel_seed(config: SelfPlayConfig, phase: int, batch: int, duel: int) -> int:
    return int(np.random.SeedSequence(config.seed, spawn_key=(phase, batch, duel)).generate_state(1)[0])


def _new_learner(config: SelfPlayConfig, role: str) -> BatchLearner:
    kind = learner_kind(config, role)
    agent: QStriker | QKeeper | DQNKeeper | LearnedKeeper
    if role == "striker":
        agent, init = QStriker(config.striker.q, learning=True), config.striker.init
    elif kind == "keeper_q":
        agent, init = QKeeper(config.keeper.q, learning=True), config.keeper.init
    elif kind == "keeper_learned":
        agent, init = LearnedKeeper(config.keeper.learned, learning=True), config.keeper.init
    else:
        agent, init = DQNKeeper(config.keeper.dqn, learning=True, seed=config.seed), config.keeper.init
    if init is None:
        return batch_learner(kind, agent)
    learner = BATCH_LEARNERS[kind].load(POLICY_DIR / f"{kind}{SUFFIX[kind]}" if init == "shipped" else Path(init))
    if isinstance(learner.agent, QKeeper):
        fine_tune(learner.agent, config.keeper.q)
    if isinstance(learner.agent, LearnedKeeper) and config.keeper.learned_step is not None:
        learner.agent.set_step_floor(config.keeper.learned_step)
    return learner


def fine_tune(keeper: QKeeper, settings: QLearnerConfig) -> None:
    """The run's learning settings (step size, selection) on a loaded table; its state space stays."""
    kept = {"state": keeper.settings.state, "hold_until_state_changes": keeper.settings.hold_until_state_changes}
    keeper.settings = settings.model_copy(update=kept)
    table = keeper.table
    table.alpha, table.gamma, table.alpha_schedule = settings.alpha, settings.gamma, settings.alpha_schedule


def _check_baselines(config: SelfPlayConfig) -> None:
    from robosoccer.agents.registry import UnknownPolicyError
    from robosoccer.sim.scene import KEEPER, STRIKER

    for names, agent in ((config.baseline_strikers, STRIKER), (config.baseline_keepers, KEEPER)):
        for name in names:
            entry = POLICIES.get(name)
            if entry is None or agent not in entry.roles or entry.action_mode not in (None, "skill"):
                raise UnknownPolicyError(f"baseline {name!r} is not a skill-mode {agent.split('_')[0]} policy")


class SelfPlayRun:
    def __init__(self, config: SelfPlayConfig, run_dir: Path, backend: LocalBackend | RayBackend) -> None:
        self.config = config
        self.dir = run_dir
        self.backend = backend
        self.env_json = config.env.model_dump_json()
        self.state = RunState()
        self.league = League(k=config.elo_k)
        self.learners: dict[str, BatchLearner] = {}

    # --- checkpoints ---------------------------------------------------------------------------------
    def _learner_file(self, role: str, checkpoint: int) -> Path:
        kind = learner_kind(self.config, role)
        return self.dir / "learners" / f"{role}-{checkpoint}{SUFFIX[kind]}"

    def _dqn_state_file(self, checkpoint: int) -> Path:
        return self.dir / "learners" / f"keeper-{checkpoint}.training_state.safetensors"

    def checkpoint(self) -> None:
        """The learners into new files, then state.json names them (the commit), then old files go."""
        s = self.state
        s.checkpoint += 1
        for role, learner in self.learners.items():
            path = self._learner_file(role, s.checkpoint)
            learner.save(path, state=self._dqn_state_file(s.checkpoint), selfplay_checkpoint=s.checkpoint)
            s.learner_files[role] = path.name
        s.league = self.league.to_dict()
        write_atomically(self.dir / "state.json", (json.dumps(asdict(s), indent=2) + "\n").encode())
        for old in (self.dir / "learners").iterdir():
            if not old.name.startswith((f"striker-{s.checkpoint}.", f"keeper-{s.checkpoint}.")):
                old.unlink()

    def start_or_resume(self) -> None:
        path = self.dir / "state.json"
        if not path.exists():
            self._start()
            return
        try:
            self.state = RunState(**json.loads(path.read_text()))
            self.league = League.from_dict(self.state.league)
        except (ValueError, KeyError, TypeError) as error:
            raise RunDirError(f"{path}: damaged ({error}); delete the run directory to start afresh") from None
        for role in ROLES:
            self.learners[role] = BATCH_LEARNERS[learner_kind(self.config, role)].load(
                self.dir / "learners" / self.state.learner_files[role], self._dqn_state_file(self.state.checkpoint)
            )

    def _start(self) -> None:
        c = self.config
        for role, names in (("striker", c.baseline_strikers), ("keeper", c.baseline_keepers)):
            for name in names:
                self.league.add(Member(name, role, "baseline", c.initial_rating))
        for role in ROLES:
            self.learners[role] = _new_learner(c, role)
            self._add_member(role, phase=-1)
        self.checkpoint()

    def _add_member(self, role: str, phase: int) -> Member:
        generation = sum(m.kind == "checkpoint" for m in self.league.of_role(role))
        member_id = f"{role}-{generation}"
        file = Path("league") / f"{member_id}{SUFFIX[learner_kind(self.config, role)]}"
        self.learners[role].save(self.dir / file, selfplay_member=member_id, phase=phase)
        return self.league.add(Member(member_id, role, "checkpoint", self._starting_rating(role), phase, str(file)))

    def current(self, role: str) -> Member:
        """The checkpoint the role's learner holds: its best on validation, or else its newest."""
        best = self.state.best.get(role)
        if best is not None:
            return self.league.get(best)
        newest = self.league.newest_checkpoint(role)
        assert newest is not None
        return newest

    def _starting_rating(self, role: str) -> float:
        """A new checkpoint starts at its predecessor's rating (the first one at the initial rating)."""
        newest = self.league.newest_checkpoint(role)
        return newest.rating if newest is not None else self.config.initial_rating

    # --- specs and jobs ------------------------------------------------------------------------------
    def member_spec(self, member: Member) -> dict[str, Any]:
        if member.kind == "baseline":
            return {"baseline": member.id}
        assert member.file is not None  # a checkpoint's file, in league/
        return learner_spec(learner_kind(self.config, member.role), self.dir / member.file)

    def _learning_spec(self, role: str) -> dict[str, Any]:
        """The learner as of the last checkpoint (every batch starts right after one), exploring."""
        path = self.dir / "learners" / self.state.learner_files[role]
        return learner_spec(learner_kind(self.config, role), path, learning=True, **self.learners[role].spec_extra())

    def opponents_for_batch(self, phase: int, batch: int) -> list[Member]:
        """Who the learner meets in each duel of a batch (drawn from the batch's own Generator)."""
        c = self.config
        role = role_of_phase(c, phase)
        pool = self.league.of_role(OTHER[role])
        newest = self.current(OTHER[role])
        rng = np.random.default_rng([c.seed, phase, batch, 1])
        weights = pfsp_weights(self.current(role).rating, pool) if c.opponent_weighting == "pfsp" else None
        chosen = []
        for _ in range(c.batch_duels):
            if newest is not None and rng.random() < c.latest_share:
                chosen.append(newest)
            elif weights is None:
                chosen.append(pool[int(rng.integers(len(pool)))])
            else:
                chosen.append(pool[weighted_index(weights, float(rng.random()))])
        return chosen

    def _job(self, seed: int, striker: dict[str, Any], keeper: dict[str, Any]) -> DuelJob:
        return DuelJob(self.env_json, self.config.max_cycles, seed, striker, keeper)

    # --- the loop ------------------------------------------------------------------------------------
    def train_batch(self, phase: int, batch: int, writer) -> list[dict[str, Any]]:
        role = role_of_phase(self.config, phase)
        learning = self._learning_spec(role)
        opponents = self.opponents_for_batch(phase, batch)
        specs = {m.id: self.member_spec(m) for m in {m.id: m for m in opponents}.values()}
        jobs = []
        for duel, opponent in enumerate(opponents):
            pair = (learning, specs[opponent.id]) if role == "striker" else (specs[opponent.id], learning)
            jobs.append(self._job(_duel_seed(self.config, phase, batch, duel), *pair))
        results = self.backend.map(run_duel_job, jobs)
        learner = self.learners[role]
        rows = []
        for duel, (opponent, result) in enumerate(zip(opponents, results, strict=True)):
            learner.update(result["updates"][role])
            striker, keeper = (
                (f"{role} (learning)", opponent.id) if role == "striker" else (opponent.id, f"{role} (learning)")
            )
            rows.append(
                {
                    "phase": phase,
                    "batch": batch,
                    "duel": duel,
                    "learning": role,
                    "striker": striker,
                    "keeper": keeper,
                    "seed": result["seed"],
                    "outcome": result["outcome"],
                    "learner_reward": result["rewards"][role],
                }
            )
        for row in rows:
            writer.writerow(row)
        return rows

    def evaluate(self, member: Member) -> list[dict[str, Any]]:
        """The new member against every member of the other role, the same seeds for each."""
        c = self.config
        spec = self.member_spec(member)
        opponents = self.league.of_role(OTHER[member.role])
        jobs, pairs = [], []
        for opponent in opponents:
            other = self.member_spec(opponent)
            striker, keeper = (member, opponent) if member.role == "striker" else (opponent, member)
            for i in range(c.eval_duels):
                pair = (spec, other) if member.role == "striker" else (other, spec)
                jobs.append(self._job(c.eval_seed + i, *pair))
                pairs.append((striker.id, keeper.id))
        results = self.backend.map(run_duel_job, jobs)
        rows = []
        for (striker_id, keeper_id), result in zip(pairs, results, strict=True):
            self.league.record_game(striker_id, keeper_id, result["goal"])
            rows.append(
                {
                    "phase": self.state.phase,
                    "striker": striker_id,
                    "keeper": keeper_id,
                    "seed": result["seed"],
                    "outcome": result["outcome"],
                }
            )
        return rows


@one_run_at_a_time
def run_selfplay(
    config: SelfPlayConfig, out: str | Path, backend: LocalBackend | RayBackend, progress: bool = True
) -> SelfPlaySummary:
    """Run (or resume) self-play in ``out`` on ``backend``."""
    from tqdm import tqdm

    _check_baselines(config)
    run_dir = claim_run_dir(config, out)
    run = SelfPlayRun(config, run_dir, backend)
    run.start_or_resume()
    s = run.state
    batches = config.duels_per_phase // config.batch_duels
    logs = Logs(run_dir, s.rows, s.duels_done)
    if config.validation_duels and not s.best:  # the starts' validation, once
        for role in ROLES:
            start = run.league.get(f"{role}-0")
            log_validation(run, start, logs)
            s.best[role] = start.id
        logs.flush()
        run.checkpoint()
    total = config.phases * config.duels_per_phase
    bar = tqdm(
        total=total,
        initial=min(s.duels_done, total),
        desc="self-play",
        unit="duel",
        disable=not progress,
        dynamic_ncols=True,
    )
    interrupted = False
    try:
        with stop_on_sigint() as stop:
            while s.phase < config.phases and not stop.requested:
                role = role_of_phase(config, s.phase)
                while s.batch < batches and not stop.requested:
                    rows = run.train_batch(s.phase, s.batch, logs.writers["episodes"])
                    s.duels_done += len(rows)
                    s.rows["episodes"] += len(rows)
                    wins = sum(_learner_won(row) for row in rows) / len(rows)
                    logs.board.add_scalar(f"train/{role}_win_rate", wins, s.duels_done)
                    s.batch += 1
                    logs.flush()
                    run.checkpoint()
                    bar.update(len(rows))
                    bar.set_postfix(phase=s.phase, learning=role, win=f"{wins:.2f}")
                if s.batch < batches:
                    break
                _finish_phase(run, role, logs)
                logs.flush()
                run.checkpoint()
            interrupted = s.phase < config.phases
            if interrupted:
                bar.write(
                    f"stopped in phase {s.phase} after {s.duels_done} training duels: checkpoint in "
                    f"{run_dir}; run the same command again to resume",
                    file=sys.stderr,
                )
    finally:
        bar.close()
        logs.close()
        if isinstance(backend, LocalBackend) and backend.workers == 1:
            close_envs()
    figures: list[Path] = []
    if not interrupted:
        from robosoccer.train.selfplay_report import write_report

        figures = write_report(run, progress)
    return SelfPlaySummary(run_dir, s.phase, s.duels_done, run.league, interrupted, figures)


def _learner_won(row: dict[str, Any]) -> bool:
    goal = row["outcome"] == "goal"
    return goal if row["learning"] == "striker" else not goal


def _finish_phase(run: SelfPlayRun, role: str, logs: Logs) -> None:
    """The learner joins the league, plays its evaluation duels; the ratings move."""
    s = run.state
    member = run._add_member(role, s.phase)
    rows = run.evaluate(member)
    for row in rows:
        logs.writers["evaluations"].writerow(row)
    s.rows["evaluations"] += len(rows)
    if run.config.validation_duels:
        log_validation(run, member, logs)
        fallback = keep_best(run, member)
        if fallback is not None:
            logs.board.add_scalar(f"validation/{role}_fell_back", 1, s.duels_done)
    for m in run.league.members:
        logs.writers["ratings"].writerow(
            {"phase": s.phase, "member": m.id, "role": m.role, "rating": round(m.rating, 3), "games": m.games}
        )
        logs.board.add_scalar(f"elo/{m.id}", m.rating, s.duels_done)
    s.rows["ratings"] += len(run.league.members)
    s.phase += 1
    s.batch = 0
