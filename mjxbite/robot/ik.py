"""Damped-least-squares differential inverse kinematics for a site (world frame), robot-agnostic.

The solver works on any compiled model: it moves only the joints it is given (by default every hinge or
slide joint on the path from the world to the site's body) and leaves the rest of ``data.qpos`` as it is.
Each step is warm-started from the previous step's solution, so a trajectory costs a few iterations per
step. For speed, solve on a model with only the arm and its tool (a scene with a soft head makes every
``mj_kinematics`` call slower) - the site pose is the same.

Errors are reported per step: ``pos_error_m`` is the distance between the site and its target,
``rot_error_rad`` the angle of the rotation between the site's and the target's orientation.

Stride: :func:`solve_batch` can solve every ``stride``-th step only and interpolate the joint angles
linearly in between. The Cartesian error this costs is second order in the interpolated segment length,
roughly ``|d2x/dq2| * (stride * |dq/dt| * dt)^2 / 8``, so it grows with ``stride**2``. Measured on a
curved 8 s path (0.064 m/s peak, wrist pitching +-17 deg, 1 ms steps): 0.02 um at stride 1, 1.4 um at
stride 10, 26 um at stride 50, 104 um at stride 100; 8000 steps take ~0.3 s at stride 1 and ~0.1 s at
stride 10 on one CPU core (600 x 8000 steps: about a minute at stride 10).
The returned errors are measured by forward kinematics at every step, interpolated ones included, so the
cost is never hidden.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

_HINGE_SLIDE = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))


def chain_joint_ids(model: mujoco.MjModel, site_name: str) -> np.ndarray:
    """Ids of the hinge/slide joints on the path from the world to ``site_name``'s body, base first."""
    body = int(model.site(site_name).bodyid[0])
    ids: list[int] = []
    while body > 0:
        adr, num = int(model.body_jntadr[body]), int(model.body_jntnum[body])
        for j in range(adr + num - 1, adr - 1, -1):
            if int(model.jnt_type[j]) in _HINGE_SLIDE:
                ids.append(j)
        body = int(model.body_parentid[body])
    return np.array(ids[::-1], dtype=int)


def _resolve_joints(
    model: mujoco.MjModel, site_name: str, joint_ids: Sequence[int | str] | None
) -> np.ndarray:
    if joint_ids is None:
        ids = chain_joint_ids(model, site_name)
    else:
        ids = np.array([model.joint(j).id if isinstance(j, str) else int(j) for j in joint_ids], dtype=int)
    if ids.size == 0:
        raise ValueError(f"no hinge/slide joints move site {site_name!r}")
    bad = [int(j) for j in ids if int(model.jnt_type[j]) not in _HINGE_SLIDE]
    if bad:
        raise ValueError(f"joints {bad} are not hinge/slide joints")
    return ids


class _Solver:
    """Scratch buffers and the DLS iteration for one (model, site, joint set)."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        site_name: str,
        joint_ids: np.ndarray,
        damping: float,
        rot_weight: float,
        max_step: float,
    ) -> None:
        self.m, self.d = model, data
        self.site = int(model.site(site_name).id)
        self.qadr = model.jnt_qposadr[joint_ids].astype(int)
        self.dadr = model.jnt_dofadr[joint_ids].astype(int)
        limited = model.jnt_limited[joint_ids].astype(bool)
        rng = model.jnt_range[joint_ids]
        self.lo = np.where(limited, rng[:, 0], -np.inf)
        self.hi = np.where(limited, rng[:, 1], np.inf)
        self.lam2 = damping**2
        self.rot_weight = rot_weight
        self.max_step = max_step
        self.jacp = np.zeros((3, model.nv))
        self.jacr = np.zeros((3, model.nv))
        self.quat = np.zeros(4)
        self.neg = np.zeros(4)
        self.dq = np.zeros(4)
        self.err = np.zeros(6)

    def fk(self, q: np.ndarray) -> None:
        self.d.qpos[self.qadr] = q
        mujoco.mj_kinematics(self.m, self.d)

    def error(self, target_pos: np.ndarray, target_quat: np.ndarray) -> tuple[float, float]:
        """Fill self.err = (dp, dr) (world frame) for the current kinematics; return their norms."""
        self.err[:3] = target_pos - self.d.site_xpos[self.site]
        mujoco.mju_mat2Quat(self.quat, self.d.site_xmat[self.site])
        mujoco.mju_negQuat(self.neg, self.quat)
        mujoco.mju_mulQuat(self.dq, target_quat, self.neg)
        mujoco.mju_quat2Vel(self.err[3:], self.dq, 1.0)
        return float(np.linalg.norm(self.err[:3])), float(np.linalg.norm(self.err[3:]))

    def solve(
        self,
        q0: np.ndarray,
        target_pos: np.ndarray,
        target_quat: np.ndarray,
        max_iters: int,
        pos_tol: float,
        rot_tol: float,
    ) -> tuple[np.ndarray, float, float]:
        q = np.clip(q0, self.lo, self.hi)
        self.fk(q)
        ep, er = self.error(target_pos, target_quat)
        w = self.rot_weight
        for _ in range(max_iters):
            if ep <= pos_tol and er <= rot_tol:
                break
            mujoco.mj_comPos(self.m, self.d)  # cdof, subtree_com for the Jacobian
            mujoco.mj_jacSite(self.m, self.d, self.jacp, self.jacr, self.site)
            jac = np.vstack((self.jacp[:, self.dadr], w * self.jacr[:, self.dadr]))
            e = self.err.copy()
            e[3:] *= w
            jjt = jac @ jac.T
            jjt[np.diag_indices(6)] += self.lam2
            step = jac.T @ np.linalg.solve(jjt, e)
            norm = np.abs(step).max()
            if norm > self.max_step:
                step *= self.max_step / norm
            q_new = np.clip(q + step, self.lo, self.hi)
            self.fk(q_new)
            ep_new, er_new = self.error(target_pos, target_quat)
            if ep_new + w * er_new > ep + w * er and norm < 1e-12:
                break
            q, ep, er = q_new, ep_new, er_new
        return q, ep, er


def _normalize_quats(quat: np.ndarray) -> np.ndarray:
    quat = np.asarray(quat, dtype=float)
    n = np.linalg.norm(quat, axis=-1, keepdims=True)
    if np.any(n < 1e-9):
        raise ValueError("target_quat contains a zero quaternion")
    return quat / n


def solve_joint_trajectory(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    site_name: str,
    target_pos: np.ndarray,
    target_quat: np.ndarray,
    q_init: np.ndarray,
    *,
    joint_ids: Sequence[int | str] | None = None,
    max_iters: int = 20,
    max_iters_first: int = 300,
    pos_tol: float = 1e-6,
    rot_tol: float = 1e-5,
    damping: float = 1e-3,
    rot_weight: float = 0.2,
    max_step: float = 0.2,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint angles that put ``site_name`` on a pose trajectory, by damped-least-squares differential IK.

    Args:
        model, data: any compiled model containing the arm; ``data`` is scratch space (its qpos at the
            solved joints is restored on return; other qpos entries are used as they are).
        site_name: the site to place (e.g. ``"flange"`` or the tool's ``"spoon_tip"``).
        target_pos: (T, 3) world positions, m.
        target_quat: (T, 4) world orientations, (w, x, y, z); normalised here.
        q_init: (n,) joint angles to start from (the warm start of step 0).
        joint_ids: ids or names of the n joints to move (default: the chain from the world to the site).
        max_iters / max_iters_first: DLS iterations per step (step 0 may start far away).
        pos_tol (m) / rot_tol (rad): per-step convergence tolerance.
        damping: DLS damping lambda (regularises near singularities).
        rot_weight: metres per radian weighting the orientation rows.
        max_step: largest joint change per iteration (rad or m).

    Returns:
        ``(q, pos_error_m, rot_error_rad)``: (T, n), (T,), (T,). Joints respect their ranges (clamped).
    """
    target_pos = np.asarray(target_pos, dtype=float)
    target_quat = _normalize_quats(target_quat)
    if target_pos.ndim != 2 or target_pos.shape[1] != 3:
        raise ValueError(f"target_pos must be (T, 3), got {target_pos.shape}")
    if target_quat.shape != (target_pos.shape[0], 4):
        raise ValueError(f"target_quat must be (T, 4) like target_pos, got {target_quat.shape}")
    ids = _resolve_joints(model, site_name, joint_ids)
    q_init = np.asarray(q_init, dtype=float)
    if q_init.shape != (ids.size,):
        raise ValueError(f"q_init must have shape ({ids.size},), got {q_init.shape}")
    solver = _Solver(model, data, site_name, ids, damping, rot_weight, max_step)
    saved = data.qpos[solver.qadr].copy()
    n_steps = target_pos.shape[0]
    q_out = np.empty((n_steps, ids.size))
    pos_err = np.empty(n_steps)
    rot_err = np.empty(n_steps)
    q = q_init
    try:
        for t in range(n_steps):
            iters = max_iters_first if t == 0 else max_iters
            q, pos_err[t], rot_err[t] = solver.solve(
                q, target_pos[t], target_quat[t], iters, pos_tol, rot_tol
            )
            q_out[t] = q
    finally:
        data.qpos[solver.qadr] = saved
    return q_out, pos_err, rot_err


def pose_errors(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    site_name: str,
    q: np.ndarray,
    target_pos: np.ndarray,
    target_quat: np.ndarray,
    *,
    joint_ids: Sequence[int | str] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Forward-kinematics position (m) and orientation (rad) errors of joint trajectory ``q`` (T, n)."""
    ids = _resolve_joints(model, site_name, joint_ids)
    solver = _Solver(model, data, site_name, ids, 0.0, 1.0, 1.0)
    target_quat = _normalize_quats(target_quat)
    saved = data.qpos[solver.qadr].copy()
    pos_err = np.empty(len(q))
    rot_err = np.empty(len(q))
    try:
        for t in range(len(q)):
            solver.fk(q[t])
            pos_err[t], rot_err[t] = solver.error(target_pos[t], target_quat[t])
    finally:
        data.qpos[solver.qadr] = saved
    return pos_err, rot_err


def solve_batch(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    site_name: str,
    target_pos: np.ndarray,
    target_quat: np.ndarray,
    q_init: np.ndarray,
    *,
    stride: int = 1,
    joint_ids: Sequence[int | str] | None = None,
    measure_all_steps: bool = True,
    **solver_kwargs: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`solve_joint_trajectory` over a batch of (B, T) targets, optionally at a stride.

    With ``stride = s > 1`` only steps 0, s, 2s, ... and the last step are solved (each warm-started from
    the previous solved step); the joint angles in between are linear interpolations. The returned errors
    are then measured by forward kinematics at every step (``measure_all_steps=True``, one
    ``mj_kinematics`` per step) so they include the interpolation error; with ``measure_all_steps=False``
    the errors at interpolated steps are interpolated too (cheaper, but hides the interpolation error).

    Args:
        target_pos: (B, T, 3); target_quat: (B, T, 4) (w, x, y, z).
        q_init: (n,) shared start, or (B, n) one per trajectory.
        solver_kwargs: passed to :func:`solve_joint_trajectory` (max_iters, pos_tol, damping, ...).

    Returns:
        ``(q, pos_error_m, rot_error_rad)`` with shapes (B, T, n), (B, T), (B, T).
    """
    target_pos = np.asarray(target_pos, dtype=float)
    target_quat = np.asarray(target_quat, dtype=float)
    if target_pos.ndim != 3 or target_pos.shape[2] != 3:
        raise ValueError(f"target_pos must be (B, T, 3), got {target_pos.shape}")
    if target_quat.shape != target_pos.shape[:2] + (4,):
        raise ValueError(f"target_quat must be (B, T, 4) like target_pos, got {target_quat.shape}")
    if stride < 1:
        raise ValueError(f"stride must be >= 1, got {stride}")
    ids = _resolve_joints(model, site_name, joint_ids)
    n_batch, n_steps = target_pos.shape[:2]
    q_init = np.asarray(q_init, dtype=float)
    q_inits = np.broadcast_to(q_init, (n_batch, ids.size))
    knots = np.unique(np.append(np.arange(0, n_steps, stride), n_steps - 1))
    steps = np.arange(n_steps)
    q_all = np.empty((n_batch, n_steps, ids.size))
    pos_all = np.empty((n_batch, n_steps))
    rot_all = np.empty((n_batch, n_steps))
    for b in range(n_batch):
        qk, pk, rk = solve_joint_trajectory(
            model, data, site_name, target_pos[b, knots], target_quat[b, knots], q_inits[b],
            joint_ids=ids, **solver_kwargs,
        )  # fmt: skip
        if knots.size == n_steps:
            q_all[b], pos_all[b], rot_all[b] = qk, pk, rk
            continue
        for i in range(ids.size):
            q_all[b, :, i] = np.interp(steps, knots, qk[:, i])
        if measure_all_steps:
            pos_all[b], rot_all[b] = pose_errors(
                model, data, site_name, q_all[b], target_pos[b], target_quat[b], joint_ids=ids
            )
        else:
            pos_all[b] = np.interp(steps, knots, pk)
            rot_all[b] = np.interp(steps, knots, rk)
    return q_all, pos_all, rot_all


def _registered_seed(model: mujoco.MjModel, ids: np.ndarray) -> np.ndarray | None:
    """home_qpos of a registered arm whose joint names (any common prefix) match the chain."""
    from mjxbite.robot import ROBOTS  # local import: the registry imports this package's modules

    names = [model.joint(int(j)).name for j in ids]
    for desc in ROBOTS.values():
        jn = desc.joint_names
        if desc.home_qpos and len(jn) == len(names):
            prefix = names[0][: len(names[0]) - len(jn[0])]
            if all(n == prefix + r for n, r in zip(names, jn, strict=True)):
                return np.array(desc.home_qpos, dtype=float)
    return None


def home_configuration(
    model: mujoco.MjModel,
    site_name: str,
    target_pos: np.ndarray,
    target_quat: np.ndarray,
    *,
    seed: np.ndarray | None = None,
    joint_ids: Sequence[int | str] | None = None,
    data: mujoco.MjData | None = None,
    max_iters: int = 2000,
    n_restarts: int = 16,
    pos_tol: float = 1e-7,
    rot_tol: float = 1e-6,
    rng_seed: int = 0,
) -> tuple[np.ndarray, float, float]:
    """Joint angles placing ``site_name`` at one pose, solved from an elbow-up seed with many iterations.

    The seed is ``seed`` if given, else the ``home_qpos`` of the registered arm whose joint names match
    (e.g. :data:`mjxbite.robot.XARM6`), else the middle of the joint ranges. If the seed does not converge,
    up to ``n_restarts`` seeds perturbed around it are tried (deterministically) and the converged solution
    closest to the seed is kept, so the result stays on the seed's branch (elbow up) where it can.

    Returns:
        ``(q, pos_error_m, rot_error_rad)``.
    """
    ids = _resolve_joints(model, site_name, joint_ids)
    own_data = data if data is not None else mujoco.MjData(model)
    if seed is None:
        seed = _registered_seed(model, ids)
    if seed is None:
        rng = model.jnt_range[ids]
        seed = np.where(model.jnt_limited[ids].astype(bool), rng.mean(axis=1), 0.0)
    seed = np.asarray(seed, dtype=float)
    target_pos = np.asarray(target_pos, dtype=float).reshape(1, 3)
    target_quat = np.asarray(target_quat, dtype=float).reshape(1, 4)
    kwargs = dict(joint_ids=ids, max_iters_first=max_iters, pos_tol=pos_tol, rot_tol=rot_tol)
    gen = np.random.default_rng(rng_seed)

    def score(cand: tuple[np.ndarray, float, float]) -> tuple[int, float]:
        converged = cand[1] <= 10 * pos_tol and cand[2] <= 10 * rot_tol
        if converged:  # among converged solutions prefer the one nearest the seed (same branch)
            return 0, float(np.linalg.norm(cand[0] - seed))
        return 1, cand[1] + 0.2 * cand[2]

    best: tuple[np.ndarray, float, float] | None = None
    for k in range(n_restarts + 1):
        start = seed if k == 0 else seed + gen.normal(scale=0.1 + 0.3 * k / n_restarts, size=seed.shape)
        q, pe, re = solve_joint_trajectory(
            model, own_data, site_name, target_pos, target_quat, start, **kwargs
        )
        cand = (q[0], float(pe[0]), float(re[0]))
        if best is None or score(cand) < score(best):
            best = cand
        if k == 0 and score(cand)[0] == 0:
            break
    assert best is not None
    return best
