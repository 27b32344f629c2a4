"""Our JAX dynamics against MuJoCo's C engine on the exported MJCF (the guarantee of docs/design.md)."""

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from helpers import ROBOT_NAMES, mujoco_reference, random_designs, random_state
from legopt.designs import get_robot
from legopt.model import dynamics as dyn
from legopt.model import loops
from legopt.export import export_design
from legopt.model.mjcf import to_mjcf
from legopt.model.tree import total_mass
from legopt.sim.initial_state import solve_initial_state

TOL = 1e-9


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_dynamics_match_mujoco(name):
    robot = get_robot(name)
    topo = robot.topology
    f = jax.jit(lambda geom, q, u: dyn.dynamics(topo, geom, q, u))
    rng = np.random.default_rng(7)
    designs = [robot.defaults()] + random_designs(robot, 5, seed=11)
    worst = 0.0
    for p in designs:
        geom = robot.build(p)
        model = mujoco.MjModel.from_xml_string(to_mjcf(topo, geom))
        data = mujoco.MjData(model)
        assert (model.nq, model.nv, model.nu) == (topo.nq, topo.nv, topo.nu_act)
        for _ in range(3):
            q, u = random_state(topo, rng)
            M, h, pos, J, Jdu = mujoco_reference(model, data, topo, q, u)
            D = f(geom, jnp.asarray(q), jnp.asarray(u))
            errs = [np.abs(np.asarray(a) - b).max() for a, b in
                    ((D.M, M), (D.h, h), (D.feet_pos, pos), (D.J_feet, J), (D.Jdu_feet, Jdu))]
            worst = max(worst, *errs)
            assert max(errs) <= TOL, f"{name}: M, h, pos, J, J̇u errors {errs}"
            assert np.allclose(D.M, np.asarray(D.M).T, atol=1e-12)
            assert np.linalg.eigvalsh(np.asarray(D.M)).min() > 0
    print(f"{name}: worst abs error vs MuJoCo {worst:.2e}")


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_total_mass(name):
    robot = get_robot(name)
    # The four hip (HAA) links carry the 1e-6 kg inertial MuJoCo requires of moving bodies.
    assert float(total_mass(robot.build(robot.defaults()))) == pytest.approx(12 + 4 * 2.37, abs=1e-5)


def test_rnea_is_mass_matrix_plus_bias(rng):
    robot = get_robot("dog-v3")
    topo, geom = robot.topology, robot.build(robot.defaults())
    q, u = random_state(topo, rng)
    udot = rng.normal(size=topo.nv)
    tau = dyn.rnea(topo, geom, q, u, udot)
    M, h = dyn.mass_matrix(topo, geom, q), dyn.bias_forces(topo, geom, q, u)
    assert np.abs(np.asarray(tau) - (np.asarray(M) @ udot + np.asarray(h))).max() < 1e-10


def test_integrate_matches_mujoco(rng):
    robot = get_robot("dog-v3")
    topo = robot.topology
    model = mujoco.MjModel.from_xml_string(to_mjcf(topo, robot.build(robot.defaults())))
    q, u = random_state(topo, rng)
    ref = q.copy()
    mujoco.mj_integratePos(model, ref, u, 0.0083)
    assert np.abs(np.asarray(dyn.integrate(jnp.asarray(q), jnp.asarray(u), 0.0083)) - ref).max() < 1e-12


@pytest.mark.parametrize("preset", ["V3-SMAV+", "V3-SMAV", "V3-PQ", "V3-PZR+"])
def test_stance_closes_and_keyframe_in_mujoco(preset):
    robot = get_robot("dog-v3")
    p = robot.vector(robot.presets[preset])
    rep = solve_initial_state(robot, p)
    assert max(rep.loop_residuals.values()) <= 1e-10
    assert rep.rank_J_ckc == 2 * len(robot.topology.loops)  # full row rank
    assert rep.dof_per_leg == {"FL": 3, "FR": 3, "HL": 3, "HR": 3}
    model = mujoco.MjModel.from_xml_string(export_design(robot, p))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "home"))
    mujoco.mj_forward(model, data)
    eq_rows = data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    # every Table II initial design is an exact parallelogram below (and the "+" ones above): one guide row each
    assert eq_rows.sum() == 3 * len(robot.topology.loops) + len(robot.guides(p)) > 3 * len(robot.topology.loops)
    assert np.abs(data.efc_pos[eq_rows]).max() <= 1e-8  # the guides hold at the standing pose too
    for s in robot.topology.feet:
        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, robot.topology.site_names[s])
        assert abs(data.site_xpos[sid][2] - robot.topology.foot_radius) < 1e-9  # the sphere touches z = 0
    data.qpos[2] -= 1e-6  # at exactly zero distance a contact may or may not register
    mujoco.mj_forward(model, data)
    feet = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, robot.topology.site_names[s]) for s in robot.topology.feet}
    ground = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "ground")
    pairs = {tuple(sorted((int(c.geom1), int(c.geom2)))) for c in data.contact[: data.ncon]}
    assert pairs == {tuple(sorted((ground, f))) for f in feet}  # the four feet, and nothing else


def test_closure_is_site_gap_and_its_derivatives(rng):
    """eq. 3 from the tree equals the planar gap of the cut sites; J and J̇u equal autodiff of it."""
    robot = get_robot("dog-v3")
    topo = robot.topology
    for p in random_designs(robot, 3, seed=3):
        geom = robot.build(p)
        q, u = random_state(topo, rng)
        q[3:7] = [1, 0, 0, 0]
        for i in range(1, topo.nb):  # HAA = 0 so that each leg plane is the world x–z plane
            if topo.axes[i] == (1.0, 0.0, 0.0):
                q[6 + i] = 0.0
        sites = np.asarray(dyn.site_positions(topo, geom, jnp.asarray(q)))
        f = np.asarray(loops.closure(topo, geom, jnp.asarray(q)))
        for k, lp in enumerate(topo.loops):
            gap = sites[lp.site_a] - sites[lp.site_b]
            assert np.allclose(f[k], gap[[0, 2]], atol=1e-14) and abs(gap[1]) < 1e-14
        clos = lambda qq: loops.closure(topo, geom, qq).reshape(-1)  # noqa: E731
        J = np.asarray(loops.loop_jacobian(topo, geom, jnp.asarray(q)))
        J_ad = np.asarray(jax.jacfwd(clos)(jnp.asarray(q)))
        assert np.abs(J[:, 6:] - J_ad[:, 7:]).max() < 1e-12 and np.abs(J[:, :6]).max() == 0
        # J̇u = d/dt (J(q(t)) u) along q̇ = u
        Jdu = np.asarray(loops.loop_bias(topo, geom, jnp.asarray(q), jnp.asarray(u)))
        Jt = lambda t: loops.loop_jacobian(topo, geom, dyn.integrate(jnp.asarray(q), jnp.asarray(u), t)) @ u  # noqa: E731
        assert np.abs(Jdu - np.asarray(jax.jacfwd(Jt)(0.0))).max() < 1e-10


def test_condition_numbers(rng):
    robot = get_robot("dog-v3")
    topo, geom = robot.topology, robot.build(robot.defaults())
    q0 = solve_initial_state(robot, robot.defaults()).q0
    kappa = np.asarray(loops.condition_numbers(topo, geom, jnp.asarray(q0)))
    J = np.asarray(loops.loop_jacobian(topo, geom, jnp.asarray(q0)))
    for k in range(len(topo.loops)):
        s = np.linalg.svd(J[2 * k : 2 * k + 2], compute_uv=False)
        assert kappa[k] == pytest.approx(s[0] / s[1], rel=1e-10)


def test_passive_condition_numbers():
    """Per loop, the 2×2 Jacobian w.r.t. the joints it solves for: upper K and C, lower P and E."""
    robot = get_robot("dog-v3")
    topo, geom = robot.topology, robot.build(robot.defaults())
    cols = loops.passive_columns(topo)
    assert [tuple(topo.joint_names[c - 6] for c in cc) for cc in cols[:2]] == [("HL_K", "HL_C"), ("HL_P", "HL_E")]
    q0 = jnp.asarray(solve_initial_state(robot, robot.defaults()).q0)
    J = np.asarray(loops.loop_jacobian(topo, geom, q0))
    kappa = np.asarray(loops.passive_condition_numbers(topo, geom, q0))
    for k, cc in enumerate(cols):
        s = np.linalg.svd(J[2 * k : 2 * k + 2][:, list(cc)], compute_uv=False)
        assert kappa[k] == pytest.approx(s[0] / s[1], rel=1e-10)


def test_guides_exactly_for_the_parallelograms():
    """Redundant links go to the loops whose opposite links are equal (to 0.01 mm), and only there."""
    robot = get_robot("dog-v3")
    names = lambda preset, **kw: sorted(g.name for g in robot.guides(robot.vector(robot.presets[preset] | kw)))  # noqa: E731
    assert names("V3-SMAV+") == ["HL_lower_four_bar_guide", "HL_upper_five_bar_guide",
                                 "HR_lower_four_bar_guide", "HR_upper_five_bar_guide"]
    assert names("V3-SMAV") == ["HL_lower_four_bar_guide", "HR_lower_four_bar_guide"]  # a2 = 40 mm: a five-bar
    assert names("V3-SMAV", b3=0.06 + 5e-6) == names("V3-SMAV")  # within the tolerance
    assert names("V3-SMAV", b3=0.06 + 2e-5) == [] and names("paper:V3-SMAV") == []
    model = mujoco.MjModel.from_xml_string(export_design(robot, robot.vector(robot.presets["paper:V3-SMAV"])))
    assert model.ntendon == 0 and model.neq == len(robot.topology.loops)
    assert get_robot("dog-v2").guides is None


@pytest.mark.parametrize("preset", ["V3-SMAV+", "V3-SMAV"])
def test_guides_are_invariants_of_the_closed_loops(preset):
    """Each guide's tendon keeps its held length wherever the loops are closed on their branch:
    turn the crank T in small steps (knee through the pantograph's change point and back), close
    the loops by Newton on their passive joints, and read MuJoCo's tendon lengths there."""
    from legopt.model.loops import passive_columns

    robot = get_robot("dog-v3")
    p = robot.vector(robot.presets[preset])
    topo, geom = robot.topology, robot.build(p)
    model = mujoco.MjModel.from_xml_string(export_design(robot, p))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    held = model.eq_data[model.eq_type == mujoco.mjtEq.mjEQ_TENDON, 0]
    assert model.ntendon == len(robot.guides(p)) == len(held) > 0
    cols = np.array([c for pair in passive_columns(topo) for c in pair])  # velocity index 6 + j ↔ qpos 7 + j
    iK, iT = (7 + topo.joint_names.index(n) for n in ("HL_K", "HL_T"))
    jf = jax.jit(lambda q: (loops.loop_jacobian(topo, geom, q)[:, cols], loops.closure(topo, geom, q).reshape(-1)))
    q, knee = data.qpos.copy(), []
    for dT in np.r_[np.full(40, -0.01), np.full(40, 0.01)]:  # T down 0.4 rad, then back
        q[[iT, iT + 7]] += dT  # HL_T and HR_T (each hind leg has 7 hinges)
        for _ in range(8):
            J, f = (np.asarray(a) for a in jf(jnp.asarray(q)))
            q[cols + 1] -= np.linalg.solve(J, f)
        assert np.abs(np.asarray(jf(jnp.asarray(q))[1])).max() < 1e-12
        d2 = mujoco.MjData(model)
        d2.qpos[:] = q
        mujoco.mj_forward(model, d2)
        assert np.abs(d2.ten_length - held).max() < 1e-9
        knee.append(q[iK])
    assert min(knee) < -np.pi / 2 < data.qpos[iK]  # through the change point (tibia ⟂ femur)
