from functools import lru_cache
from types import SimpleNamespace

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from helpers import central_difference
from legopt.control.planner import (
    GaitConfig, PlannerState, base_reference, catmull_rom,
    contact_schedule, plan, planner_init, raibert_foothold,
)
from legopt.sim.tasks import H as DT
from legopt.sim.tasks import N as N_STEPS
from legopt.sim.tasks import TASKS, reference


def task(name):
    """The planner's reference of a named task (height, velocity, trot)."""
    return reference(name)

CFG = GaitConfig()
P = CFG.stride_period
HIP_OFFSETS = jnp.array([[0.3, 0.15, 0.0], [0.3, -0.15, 0.0],
                         [-0.3, 0.15, 0.0], [-0.3, -0.15, 0.0]])   # FL FR HL HR
BASE0 = jnp.array([0.0, 0.0, 0.48])


def _settings(spec):
    """What `plan` reads of the step's Controller (control/step.py): the reference, gait, base anchor and h."""
    return SimpleNamespace(ref=spec, gait=CFG, base0=BASE0, h=DT)
FEET0 = HIP_OFFSETS * jnp.array([1.0, 1.0, 0.0])                    # under the hips, z = 0


# ------------------------------------------------------------------------ schedule

def _schedule(spec, ts):
    return jax.jit(jax.vmap(lambda t: contact_schedule(t, spec, CFG)))(ts)


def test_stand_keeps_all_feet_down():
    c, s = _schedule(task("stand"), jnp.linspace(0.0, 5.0, 2001))
    assert np.all(c == 1.0) and np.all(s == 0.0)


def test_trot_schedule():
    ts = jnp.linspace(0.0, 4.5, 45001)
    c, s = _schedule(task("nominal-trot"), ts)
    c, s, ts = np.asarray(c), np.asarray(s), np.asarray(ts)
    assert np.all(c[ts < CFG.settle_time] == 1.0)                       # settle: all down
    assert np.all(c[:, 0] == c[:, 3]) and np.all(c[:, 1] == c[:, 2])    # diagonals
    assert np.all(s[:, 0] == s[:, 3]) and np.all(s[:, 1] == s[:, 2])
    assert np.all(c.sum(1) >= 2)                                        # never < 2 down
    assert np.all((1 - c[:, 0]) * (1 - c[:, 1]) == 0)                   # diagonals alternate
    assert np.any(c.sum(1) == 2) and np.any(c.sum(1) == 4)
    assert np.all((s >= 0) & (s <= 1)) and np.all(s[c == 1] == 0)
    # stance fraction over one stride = duty factor
    one_stride = (ts >= CFG.settle_time) & (ts < CFG.settle_time + P)
    np.testing.assert_allclose(c[one_stride].mean(0), CFG.duty_factor, atol=2e-3)
    # swing phase runs linearly: FL at stride phase 0.8 is half-way through its swing
    c1, s1 = contact_schedule(CFG.settle_time + 0.8 * P, task("nominal-trot"), CFG)
    np.testing.assert_allclose(c1, [0, 1, 1, 0])
    np.testing.assert_allclose(s1, [0.5, 0, 0, 0.5], atol=1e-12)


# --------------------------------------------------------------------- Catmull-Rom

PTS = jnp.asarray(np.random.default_rng(0).normal(size=(5, 3)))
_cr = jax.jit(catmull_rom, static_argnums=2)


@pytest.mark.parametrize("ends", ["reflect", "duplicate"])
def test_catmull_rom_interpolates_and_derivatives(ends):
    K = PTS.shape[0]
    pos, _, _ = _cr(PTS, jnp.linspace(0.0, 1.0, K), ends)
    np.testing.assert_allclose(pos, PTS, atol=1e-12)

    s = jnp.array([0.03, 0.2, 0.37, 0.6, 0.81, 0.97])        # away from the knots
    eps = 1e-6
    p, d1, d2 = _cr(PTS, s, ends)
    pp, d1p, _ = _cr(PTS, s + eps, ends)
    pm, d1m, _ = _cr(PTS, s - eps, ends)
    np.testing.assert_allclose(d1, (pp - pm) / (2 * eps), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(d2, (d1p - d1m) / (2 * eps), rtol=1e-6, atol=1e-6)

    # C1 at an interior knot; end tangents as documented
    knot = 1.0 / (K - 1)
    _, a, _ = _cr(PTS, knot - 1e-9, ends)
    _, b, _ = _cr(PTS, knot + 1e-9, ends)
    np.testing.assert_allclose(a, b, atol=1e-6)
    _, d0, _ = _cr(PTS, 0.0, ends)
    scale = 1.0 if ends == "reflect" else 0.5
    np.testing.assert_allclose(d0, scale * (PTS[1] - PTS[0]) * (K - 1), atol=1e-12)

    # differentiable in the points (the spline is linear in them)
    jac = jax.jacfwd(lambda q: _cr(q, 0.37, ends)[0])(PTS)
    assert np.all(np.isfinite(jac))
    np.testing.assert_allclose(jnp.einsum("ikj,kj->i", jac, PTS), p[2], atol=1e-12)


# -------------------------------------------------------------------- base reference

@pytest.mark.parametrize("name", list(TASKS))
def test_base_reference(name):
    spec = task(name)
    base0 = jnp.array([0.1, -0.05, 0.46])
    ref = jax.jit(jax.vmap(lambda t: base_reference(t, spec, CFG, base0)))
    ts = jnp.linspace(0.0, 4.2, 400)
    eps = 1e-6
    r, rp, rm = ref(ts), ref(ts + eps), ref(ts - eps)
    np.testing.assert_allclose(r.vel, (rp.pos - rm.pos) / (2 * eps), atol=1e-7)
    np.testing.assert_allclose(r.acc, (rp.vel - rm.vel) / (2 * eps), atol=1e-6)
    for f in (r.rpy, r.omega, r.domega):
        assert np.all(f == 0)
    np.testing.assert_allclose(r.pos[:, 1], base0[1])

    r0 = jax.tree_util.tree_map(lambda a: a[0], ref(jnp.zeros(1)))
    np.testing.assert_allclose(r0.pos, base0)
    np.testing.assert_allclose(r0.vel, 0.0)

    t_end = CFG.settle_time + CFG.ramp_time
    for t in (t_end, t_end + 1.3):
        rt = jax.tree_util.tree_map(lambda a: a[0], ref(jnp.array([t])))
        np.testing.assert_allclose(rt.pos[2], spec.height, atol=1e-12)
        np.testing.assert_allclose(rt.vel, [spec.velocity, 0, 0], atol=1e-12)
        np.testing.assert_allclose(rt.acc, 0.0, atol=1e-12)
        # x integrates the ramp: half the ramp time at the final speed, then cruise
        x = base0[0] + spec.velocity * (CFG.ramp_time / 2 + t - t_end)
        np.testing.assert_allclose(rt.pos[0], x, atol=1e-12)
    assert np.all(ref(jnp.linspace(0, CFG.settle_time, 20)).vel[:, 0] == 0)


# ------------------------------------------------------------- closed-loop rollout

@jax.jit
def _rollout(spec, dv):
    """508 steps with a robot that tracks perfectly: measured feet = last targets,
    base on its reference, measured base velocity = reference + dv."""
    def step(carry, k):
        state, feet = carry
        t = k * DT
        ref = base_reference(t, spec, CFG, BASE0)
        state, tg = plan(_settings(spec), state, t, ref.vel + dv, ref.pos + HIP_OFFSETS, feet)
        return (state, tg.feet_pos), (tg, state)
    return jax.lax.scan(step, (planner_init(FEET0), FEET0), jnp.arange(N_STEPS))[1]


@lru_cache(None)
def rollout(name, dv=(0.0, 0.0, 0.0)):
    return jax.tree_util.tree_map(np.asarray, _rollout(task(name), jnp.asarray(dv)))


def _touchdowns(tg, st, foot):
    c = tg.contact[:, foot]
    ks = np.nonzero((c[1:] == 1) & (c[:-1] == 0))[0] + 1
    return ks, st.stance_pos[ks, foot]


@pytest.mark.parametrize("name", ["nominal-trot", "power-trot", "crouched-trot"])
def test_rollout_stance_and_swing(name):
    tg, st = rollout(name)
    c, fp = tg.contact, tg.feet_pos
    assert np.all(np.isfinite(fp)) and np.all(np.isfinite(tg.feet_acc))
    both = (c[1:] == 1) & (c[:-1] == 1)
    assert np.all(np.abs(fp[1:] - fp[:-1])[both] == 0.0)           # stance: zero drift
    assert np.all(tg.feet_vel[c == 1] == 0) and np.all(tg.feet_acc[c == 1] == 0)
    # the targets never jump (lift-off and touchdown included)
    # (peak speeds of the spline: 4/3 of the mean horizontally, 3 h / T_swing vertically)
    stride = task(name).velocity * P
    vmax = 1.1 * max(4 / 3 * stride, 3 * CFG.swing_height) / CFG.swing_time
    assert np.abs(np.diff(fp, axis=0)).max() < vmax * DT
    # apex: each swing reaches swing_height above the ground, never more, never below;
    # the ground stays where it was (touchdown errors do not accumulate)
    z = fp[:, :, 2]
    assert z.min() > -1e-12 and z.max() < CFG.swing_height + 1e-3
    assert np.all(st.stance_pos[:, :, 2] == 0.0)  # the stance target z is the ground (FEET0: z = 0)
    for foot in range(4):
        swing = c[:, foot] == 0
        edges = np.diff(np.r_[0, swing.astype(int), 0])
        for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]):
            if b - a > 30:                                         # complete swings only
                np.testing.assert_allclose(z[a:b, foot].max(), CFG.swing_height, atol=1e-3)
    # in swing the target vel/acc are the backward and second differences of the sampled
    # targets, as semi-implicit Euler moves a foot (exact here: with the measured velocity
    # on its reference the re-planned foothold does not move)
    t = np.arange(N_STEPS) * DT
    inner = (c[1:-1] == 0) & (c[2:] == 0) & (c[:-2] == 0) & (t[1:-1, None] > 2.0)
    fv, fa = tg.feet_vel, tg.feet_acc
    ev = np.abs(fv[1:-1] - (fp[1:-1] - fp[:-2]) / DT).max(-1)[inner]
    ea = np.abs(fa[1:-1] - (fp[2:] - 2 * fp[1:-1] + fp[:-2]) / DT**2).max(-1)[inner]
    assert ev.max() < 1e-9 and ea.max() < 1e-7
    # the swing starts where and when the foot lifts off: the first swing sample is the
    # lift-off point at rest; the last two swing steps are flagged as the landing
    k, f = np.nonzero((c[1:] == 0) & (c[:-1] == 1))
    assert np.all(fp[k + 1, f] == fp[k, f]) and np.all(fv[k + 1, f] == 0)
    k, f = np.nonzero((c[:-1] == 0) & (c[1:] == 1))
    assert np.all(tg.landing[k, f] == 1) and np.all(tg.landing[k - 1, f] == 1) and np.all(tg.landing[k - 2, f] == 0)
    assert tg.landing.sum() == 2 * len(k) and np.all(tg.landing[c == 1] == 0)


@pytest.mark.parametrize("name", ["nominal-trot", "power-trot"])
def test_stride_length_and_centred_stance(name):
    v = task(name).velocity
    tg, st = rollout(name)
    steady = CFG.settle_time + CFG.ramp_time + CFG.swing_time
    for foot in range(4):
        ks, td = _touchdowns(tg, st, foot)
        ks, td = ks[ks * DT > steady], td[ks * DT > steady]
        assert len(ks) >= 2
        np.testing.assert_allclose(np.diff(td[:, 0]), v * P, atol=1e-3)
        np.testing.assert_allclose(td[:, 1], FEET0[foot, 1], atol=1e-9)
        # Raibert feed-forward: the foot lands T_stance/2 * v ahead of its hip,
        # so the stance is centred under the hip
        # (hip at the exact touchdown time, which precedes step ks by up to DT)
        late = np.mod((ks * DT - CFG.settle_time) / P + CFG.phase_offsets[foot], 1.0) * P
        hip_x = tg.base.pos[ks, 0] - v * late + HIP_OFFSETS[foot, 0]
        np.testing.assert_allclose(td[:, 0] - hip_x, 0.5 * CFG.stance_time * v, atol=2.5e-3)


def test_crouched_trot_steps_in_place():
    tg, st = rollout("crouched-trot")
    for foot in range(4):
        ks, td = _touchdowns(tg, st, foot)
        assert len(ks) >= 4
        np.testing.assert_allclose(td[:, :2], FEET0[foot, None, :2] + 0 * td[:, :2], atol=1e-9)
        np.testing.assert_allclose(td[:, 2], 0.0, atol=1e-3)
    np.testing.assert_allclose(tg.base.pos[-1, 2], 0.42, atol=1e-12)


def test_stand_feet_never_move():
    tg, _ = rollout("stand")
    assert np.all(tg.contact == 1)
    np.testing.assert_allclose(tg.feet_pos, np.broadcast_to(FEET0, tg.feet_pos.shape))


def test_raibert_feedback_moves_footholds():
    dv = (0.2, -0.1, 0.0)                      # measured velocity exceeds the reference
    tg0, st0 = rollout("nominal-trot")
    tg1, st1 = rollout("nominal-trot", dv)
    for foot in range(4):
        ks0, td0 = _touchdowns(tg0, st0, foot)
        ks1, td1 = _touchdowns(tg1, st1, foot)
        np.testing.assert_array_equal(ks0, ks1)
        shift = td1 - td0
        # the touchdown x, y are measured one step before the spline ends, where the
        # foothold's weight is just below 1: the shift is k·dv to within a fraction of a percent
        np.testing.assert_allclose(shift[:, :2], np.broadcast_to(
            CFG.raibert_gain * np.array(dv[:2]), shift[:, :2].shape), rtol=5e-3, atol=1e-9)
        np.testing.assert_allclose(shift[:, 2], 0.0, atol=1e-12)
    # direct form: the foothold is linear in the velocity error with slope k
    v_ref, zeros = jnp.array([0.4, 0.0, 0.0]), jnp.zeros(4)
    spec = task("nominal-trot")
    f0 = raibert_foothold(HIP_OFFSETS, v_ref, v_ref, zeros, zeros, spec)
    f1 = raibert_foothold(HIP_OFFSETS, v_ref + jnp.asarray(dv), v_ref, zeros, zeros, spec)
    np.testing.assert_allclose(f1[:, :2] - f0[:, :2],
                               np.broadcast_to(CFG.raibert_gain * np.array(dv[:2]), (4, 2)))


# --------------------------------------------------------------------- derivatives

def test_jacobian_wrt_state_matches_central_differences():
    spec = task("nominal-trot")
    t = CFG.settle_time + 3.8 * P        # FL, HR at the swing apex; FR, HL in stance
    contact, _ = contact_schedule(t, spec, CFG)
    ref = base_reference(t, spec, CFG, BASE0)
    steady = PlannerState(FEET0 + jnp.array([0.9, 0.0, 0.0]), FEET0 + jnp.array([1.1, 0, 0]),
                          contact, FEET0[:, 2], jnp.zeros(4), -jnp.ones(4))
    switching = steady._replace(prev_contact=1 - contact)   # every foot changes phase now
    base_pos = ref.pos + jnp.array([0.01, -0.02, 0.005])
    v = ref.vel + jnp.array([0.05, 0.03, -0.01])
    feet = steady.stance_pos + 0.01

    @jax.jit
    def f(state, base_pos, base_vel, feet):
        _, tg = plan(_settings(spec), state, t, base_vel, base_pos + HIP_OFFSETS, feet)
        return jnp.concatenate([tg.feet_pos.ravel(), tg.feet_vel.ravel(),
                                tg.feet_acc.ravel(), tg.base.pos, tg.base.vel])

    def central(state, argnum, eps=1e-3):   # the targets are linear in these inputs: no truncation
        # error, and a larger step keeps the 1/h² of the acceleration target from amplifying round-off
        args = [state, base_pos, v, feet]
        def at(x):
            a = list(args)
            a[argnum] = jnp.asarray(x).reshape(a[argnum].shape)
            return f(*a)
        return central_difference(at, np.asarray(args[argnum]).ravel(), eps)

    jac = jax.jit(jax.jacfwd(f, argnums=(1, 2, 3)))
    for state in (steady, switching):
        Jb, Jv, Jf = jac(state, base_pos, v, feet)
        for J, argnum in ((Jb, 1), (Jv, 2), (Jf.reshape(Jf.shape[0], -1), 3)):
            assert np.all(np.isfinite(J))
            np.testing.assert_allclose(J, central(state, argnum), atol=1e-8)

    Jb, Jv, Jf = jac(steady, base_pos, v, feet)
    Jp = Jv[:12].reshape(4, 3, 3)
    # only the swing feet react to the velocity, through the Raibert term (z never);
    # at the apex the target is the mid-point of lift-off and foothold: d/dv = k/2
    assert np.all(Jp[1] == 0) and np.all(Jp[2] == 0) and np.all(Jp[:, 2] == 0)
    for foot in (0, 3):
        np.testing.assert_allclose(Jp[foot, :2, :2], 0.5 * CFG.raibert_gain * np.eye(2),
                                   rtol=1e-6, atol=1e-12)
        # the foothold follows the hip, hence the base, in x and y: d/dbase = 1/2
        np.testing.assert_allclose(Jb[3 * foot:3 * foot + 3], 0.5 * np.diag([1, 1, 0]),
                                   atol=1e-12)
    assert np.all(Jf == 0)                # no transition: measured feet are not used
    # at the transitions the measured feet become the stance target in x, y (its z is the
    # ground) and the lift-off point, where the swing's first sample sits (d/dfeet = I)
    Jf = jac(switching, base_pos, v, feet)[2][:12].reshape(4, 3, 4, 3)
    for foot in range(4):
        gain = np.diag([1.0, 1.0, 0.0]) if contact[foot] else np.eye(3)
        np.testing.assert_allclose(Jf[foot, :, foot], gain, atol=1e-12)


def test_unknown_task_lists_valid_names():
    assert float(task("power-trot").velocity) == 0.8
    with pytest.raises(ValueError) as err:
        task("gallop")
    for name in TASKS:
        assert name in str(err.value)
