"""MJX-JAX: ``jax.vmap`` over the batch, ``lax.scan`` over steps, jit once per sweep; scenes without flex.

MJX-JAX matches contact sensors by geom only (not by body), so this engine builds the same readout that
the scene's sensors give C MuJoCo and MuJoCo Warp from MJX's contact arrays: the K strongest spoon
contacts (found, force in the contact frame, dist, pos), the net force the spoon exerts on the head,
the jaw angle, the spoon tip position and the kinetic energy, written at the scene's sensor addresses.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from mjxbite.engines.base import Engine, EngineResult, Progress, TraceBuffer
from mjxbite.metrics import SLOT_WIDTH
from mjxbite.scene import SPOON_BODY, SPOON_SITE, Scene, controls_for
from mjxbite.trajectory import TrajectoryBatch

__all__ = ["MjxEngine"]

_SUPPORTED_INTEGRATORS = {mujoco.mjtIntegrator.mjINT_EULER, mujoco.mjtIntegrator.mjINT_IMPLICITFAST}


def _sensorless_model(scene: Scene) -> mujoco.MjModel:
    """The scene without sensors or the energy flag (MJX-JAX supports neither here)."""
    spec = mujoco.MjSpec.from_string(scene.xml)
    for sensor in list(spec.sensors):
        spec.delete(sensor)
    spec.option.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_ENERGY)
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
        return None

    def run(self, scene: Scene, plan: TrajectoryBatch, progress: Progress | None = None) -> EngineResult:
        import jax
        import jax.numpy as jp
        from mujoco import mjx
        from mujoco.mjx._src import support

        t0 = time.perf_counter()
        model = _sensorless_model(scene)
        layout = scene.layout
        controls = controls_for(scene, plan)
        nworld, nstep = controls.batch_size, controls.nstep
        m = mjx.put_model(model)
        data0 = mujoco.MjData(model)
        data0.qpos[:] = scene.initial_state()[1 : 1 + model.nq]
        mujoco.mj_forward(model, data0)
        d0 = mjx.put_data(model, data0)

        spoon = model.body(SPOON_BODY).id
        spoon_geoms = jp.asarray(np.flatnonzero(model.geom_bodyid == spoon))
        site = model.site(SPOON_SITE).id
        jaw_adr = int(model.jnt_qposadr[model.joint("jaw").id])
        slots = layout.contact_slots
        mocap = scene.mocap_id
        ncon = int(d0._impl.contact.dist.shape[0])

        def readout(d) -> jax.Array:
            con = d._impl.contact
            involved = jp.isin(con.geom[:, 0], spoon_geoms) | jp.isin(con.geom[:, 1], spoon_geoms)
            active = involved & (con.dist < con.includemargin)
            # Every contact of these scenes has condim 3; MJX's efc addresses are static per condim.
            found3, idx3 = support.contact_force_dim(m, d, 3)
            force = jp.zeros((ncon, 3)).at[idx3].set(found3[:, :3])
            force_world = jp.einsum("ci,cij->cj", force, con.frame)
            # The sensor's net force is what the spoon exerts: +f on geom[1] when the spoon is geom[0].
            sign = jp.where(jp.isin(con.geom[:, 0], spoon_geoms), 1.0, -1.0)
            net = jp.sum(jp.where(active[:, None], sign[:, None] * force_world, 0.0), axis=0)
            magnitude = jp.where(active, jp.linalg.norm(force, axis=1), -1.0)
            k = min(slots, ncon)
            _, top = jax.lax.top_k(magnitude, k)
            found = jp.sum(active).astype(float)
            keep = active[top]
            slot = (
                jp.concatenate(
                    [jp.full((k, 1), found), force[top], con.dist[top, None], con.pos[top]], axis=1
                )
                * keep[:, None]
            )
            block = jp.zeros((slots, SLOT_WIDTH)).at[:k].set(slot)
            qvel = d.qvel
            kinetic = 0.5 * jp.dot(qvel, support.mul_m(m, d, qvel))
            out = jp.zeros(layout.nsensordata)
            out = out.at[layout.contact_adr : layout.contact_adr + slots * SLOT_WIDTH].set(block.ravel())
            out = out.at[layout.net_adr : layout.net_adr + 3].set(net)
            out = out.at[layout.jaw_adr].set(d.qpos[jaw_adr])
            out = out.at[layout.tip_pos_adr : layout.tip_pos_adr + 3].set(d.site_xpos[site])
            return out.at[layout.kinetic_adr].set(kinetic)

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
        buffer = TraceBuffer(scene, plan)
        chunk = min(self.chunk_steps, nstep)
        compiled = None
        compile_s = 0.0
        t_run = 0.0
        for start in range(0, nstep, chunk):
            stop = min(start + chunk, nstep)
            pad = chunk - (stop - start)  # the last chunk is padded so that one compiled shape serves all

            def window(a: np.ndarray, start: int = start, stop: int = stop, pad: int = pad) -> jax.Array:
                w = a[:, start:stop]
                if pad:
                    w = np.concatenate([w, np.repeat(w[:, -1:], pad, axis=1)], axis=1)
                return jp.asarray(w)

            args = (d, window(controls.ctrl), window(mpos_all), window(mquat_all))
            if compiled is None:
                compiled = run_chunk.lower(*args).compile()
                compile_s = time.perf_counter() - t0
                t_run = time.perf_counter()
            d, sensordata = compiled(*args)
            sensordata = np.asarray(sensordata)[:, : stop - start]
            buffer.add_sensordata(slice(None), start, sensordata.astype(np.float64))
            if progress:
                progress((stop - start) * nworld)
        device = jax.devices()[0]
        return buffer.result(
            compile_s=compile_s,
            run_s=time.perf_counter() - t_run,
            device=f"mjx:{device.platform} ({device.device_kind})",
        )
