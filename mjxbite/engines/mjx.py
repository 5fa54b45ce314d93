"""MJX-JAX: ``jax.vmap`` over the batch, ``lax.scan`` over steps, jit once per sweep; scenes without flex.

The per-step record of :mod:`mjxbite.readout` is computed in JAX from MJX's contact arrays (every
spoon-head contact, classed soft or bone by the scene's geom table), with the net force the spoon
exerts on the head, the jaw angle, the spoon tip position and the kinetic energy. MJX-JAX runs no
sensors here, so these come from the state directly. No flex: the per-vertex columns stay 0.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from mjxbite.engines.base import Engine, EngineError, Progress, TraceBuffer
from mjxbite.engines.settle import INTEGRATION, start_of
from mjxbite.readout import NREDUCED, REDUCED, Tissue
from mjxbite.scene import SPOON_SITE, Scene, controls_for
from mjxbite.trajectory import TrajectoryBatch
from mjxbite.types import Batch

__all__ = ["MjxEngine"]

_SUPPORTED_INTEGRATORS = {mujoco.mjtIntegrator.mjINT_EULER, mujoco.mjtIntegrator.mjINT_IMPLICITFAST}


def _sensorless_model(scene: Scene) -> mujoco.MjModel:
    """The scene without sensors (MJX-JAX supports none of them here)."""
    spec = mujoco.MjSpec.from_string(scene.xml)
    for sensor in list(spec.sensors):
        spec.delete(sensor)
    return spec.compile()


class MjxEngine(Engine):
    """MJX-JAX over the batch (GPU when JAX has one, else JAX's CPU backend)."""

    name = "mjx"

    def __init__(self, chunk_steps: int = 500) -> None:
        self.chunk_steps = chunk_steps

    @classmethod
    def unsupported(cls, scene: Scene) -> str | None:
        if scene.has_flex:
            return "flex (the soft head) is not implemented in MJX-JAX; use the warp or cpu engine"
        if scene.model.opt.integrator not in _SUPPORTED_INTEGRATORS:
            name = mujoco.mjtIntegrator(scene.model.opt.integrator).name
            return f"integrator {name} is not supported by this engine; use Euler or implicitfast"
        if scene.jaw_law is not None:
            return "a closed-loop bite needs a per-world clock, which the mjx engine has not: use cpu or warp"
        return None

    def run(self, scene: Scene, plan: TrajectoryBatch, progress: Progress | None = None) -> Batch:
        if plan.timing.closed_loop or plan.timing.force_limited:
            # MJX-JAX runs a whole chunk as one lax.scan over precomputed inputs: it has no per-world clock.
            raise EngineError(
                "the mjx engine runs open-loop plans only: use engine 'cpu' (or 'warp') for "
                "timing.bite_mode 'closed_loop' or timing.force_limit 'hold' / 'back_off'"
            )
        import jax
        import jax.numpy as jp
        from mujoco import mjx
        from mujoco.mjx._src import support

        t0 = time.perf_counter()
        model = _sensorless_model(scene)
        controls = controls_for(scene, plan)
        nworld, nstep = controls.batch_size, controls.nstep
        buffer = TraceBuffer(scene, plan)
        start = start_of(scene, plan, controls)
        if not start.apply(buffer, loop_active=False):
            return buffer.result(device="mjx (not run: every trajectory failed in the shared settle)")
        m = mjx.put_model(model)
        data0 = mujoco.MjData(model)  # the scene's state layout: its sensors hold no state
        mujoco.mj_setState(model, data0, start.state, INTEGRATION)
        mujoco.mj_forward(model, data0)
        d0 = mjx.put_data(model, data0)

        spoon_geoms = jp.asarray(scene.readout.spoon_geoms)
        geom_tissue = jp.asarray(scene.readout.geom_tissue.astype(np.int32))
        site = model.site(SPOON_SITE).id
        jaw_adr = int(model.jnt_qposadr[model.joint("jaw").id])
        lip_depth = scene.readout.lip_zone_depth_m
        mocap = scene.mocap_id
        ncon = int(d0._impl.contact.dist.shape[0])

        def readout(d) -> jax.Array:
            con = d._impl.contact
            spoon0 = jp.isin(con.geom[:, 0], spoon_geoms)
            spoon1 = jp.isin(con.geom[:, 1], spoon_geoms)
            partner = geom_tissue[jp.where(spoon0, con.geom[:, 1], con.geom[:, 0])]
            tissue = jp.where((spoon0 ^ spoon1) & (con.dist < con.includemargin), partner, int(Tissue.NONE))
            head = tissue != int(Tissue.NONE)
            soft = tissue == int(Tissue.SOFT)
            bone = tissue == int(Tissue.BONE)
            # Every contact of these scenes has condim 3; MJX's efc addresses are static per condim.
            found3, idx3 = support.contact_force_dim(m, d, 3)
            force = jp.zeros((ncon, 3)).at[idx3].set(found3[:, :3])
            normal = jp.where(head, force[:, 0], 0.0)
            force_world = jp.einsum("ci,cij->cj", force, con.frame)
            # The sensor's net force is what the spoon exerts: +f on geom[1] when the spoon is geom[0].
            sign = jp.where(spoon0, 1.0, -1.0)
            net = jp.sum(jp.where(head[:, None], sign[:, None] * force_world, 0.0), axis=0)
            count = jp.sum(head)
            total = jp.sum(normal)
            qvel = d.qvel
            out = jp.zeros(NREDUCED)
            values = {
                "force_mean_n": jp.where(count > 0, total / jp.maximum(count, 1), 0.0),
                "force_sum_n": total,
                "contact_count": count,
                "soft_force_n": jp.sum(jp.where(soft, normal, 0.0)),
                "soft_contact_count": jp.sum(soft),
                "bone_force_n": jp.sum(jp.where(bone, normal, 0.0)),
                "bone_contact_count": jp.sum(bone),
                "max_contact_force_n": jp.max(normal, initial=0.0),
                "lip_force_n": jp.sum(jp.where(soft & (con.pos[:, 0] > -lip_depth), normal, 0.0)),
                "jaw_angle_rad": d.qpos[jaw_adr],
                "kinetic_energy_j": 0.5 * jp.dot(qvel, support.mul_m(m, d, qvel)),
                "min_contact_dist_m": jp.min(jp.where(head, con.dist, 0.0), initial=0.0),
            }
            for name, value in values.items():
                out = out.at[REDUCED[name]].set(value)
            out = out.at[REDUCED["net_force_x_n"] : REDUCED["net_force_x_n"] + 3].set(net)
            out = out.at[REDUCED["tip_x_m"] : REDUCED["tip_x_m"] + 3].set(d.site_xpos[site])
            finite = jp.all(jp.isfinite(out)) & jp.all(jp.isfinite(d.qpos)) & jp.all(jp.isfinite(qvel))
            return out.at[REDUCED["finite"]].set(finite.astype(float))

        def one_step(d, inputs):
            ctrl, mpos, mquat = inputs
            d = d.replace(ctrl=ctrl)
            if mocap is not None:
                d = d.replace(
                    mocap_pos=d.mocap_pos.at[mocap].set(mpos), mocap_quat=d.mocap_quat.at[mocap].set(mquat)
                )
            d = mjx.step(m, d)
            return d, readout(d)

        @jax.jit
        def run_chunk(d, ctrl, mpos, mquat):
            # vmap over worlds of a scan over steps: inputs are (B, t, ...).
            return jax.vmap(lambda dd, c, p, q: jax.lax.scan(one_step, dd, (c, p, q)))(d, ctrl, mpos, mquat)

        d = jax.tree_util.tree_map(lambda x: jp.broadcast_to(x, (nworld, *x.shape)), d0)
        zeros_pos = np.zeros((nworld, nstep, 3))
        zeros_quat = np.tile([1.0, 0, 0, 0], (nworld, nstep, 1))
        mpos_all = controls.mocap_pos if controls.mocap_pos is not None else zeros_pos
        mquat_all = controls.mocap_quat if controls.mocap_quat is not None else zeros_quat
        if progress:
            progress(nworld * start.step)
        chunk = min(self.chunk_steps, nstep - start.step)
        compiled = None
        compile_s = 0.0
        t_run = 0.0
        for first in range(start.step, nstep, chunk):
            stop = min(first + chunk, nstep)
            pad = chunk - (stop - first)  # the last chunk is padded so that one compiled shape serves all

            def window(a: np.ndarray, first: int = first, stop: int = stop, pad: int = pad) -> jax.Array:
                w = a[:, first:stop]
                if pad:
                    w = np.concatenate([w, np.repeat(w[:, -1:], pad, axis=1)], axis=1)
                return jp.asarray(w)

            args = (d, window(controls.ctrl), window(mpos_all), window(mquat_all))
            if compiled is None:
                compiled = run_chunk.lower(*args).compile()
                compile_s = time.perf_counter() - t0
                t_run = time.perf_counter()
            d, records = compiled(*args)
            buffer.add(slice(None), first, np.asarray(records)[:, : stop - first].astype(np.float64))
            if progress:
                progress((stop - first) * nworld)
        device = jax.devices()[0]
        return buffer.result(
            compile_s=compile_s,
            run_s=time.perf_counter() - t_run,
            device=f"mjx:{device.platform} ({device.device_kind})",
        )
