"""The sinew Python module (python/sinew_python.cpp) against the program: the same values, the
same JSON documents (the analyses run in-process, on the functions the commands call:
compiler/cli/analyses.h) and the same error messages, and its batched evaluation against a
loop. Run by CTest (python/CMakeLists.txt) from the source tree, with PYTHONPATH at the build
tree's module (which finds the build tree's program next to it)."""
import json
import subprocess

import numpy as np
import pytest

import sinew

QUAIL = "specs/quail_leg.yaml"
PENDULUM = "specs/double_pendulum_plus.yaml"
CHAIN = "specs/bench/chain_3.yaml"  # three links with masses and inertias: M positive definite
BAR = "tests/specs/bar_stop.yaml"  # a bar falling onto a joint stop with restitution


def program(*args):
    """The build tree's program: (exit status, stdout, stderr)."""
    r = subprocess.run([sinew.program(), *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def document(*args):
    """The JSON document the program prints for `args`."""
    status, out, err = program(*args)
    assert out, err
    return json.loads(out)


def plain(x):
    """A result of the module as the JSON parser gives it: arrays to lists, dicts and lists
    element by element. The program's JSON prints every double so that it reads back exactly,
    so equal documents are equal to the last bit."""
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, dict):
        return {k: plain(v) for k, v in x.items()}
    if isinstance(x, list):
        return [plain(v) for v in x]
    return x


def same_message(call, *args):
    """call() raises sinew.UserError with the message the program prints (its last lines: notes
    come before it) for `args`, exit status 1."""
    status, _, err = program(*args)
    assert status == 1, err
    with pytest.raises(sinew.UserError) as e:
        call()
    assert err.strip().endswith(str(e.value)), (str(e.value), err)


@pytest.fixture(scope="module")
def quail():
    return sinew.open_model(QUAIL)


@pytest.fixture(scope="module")
def pendulum():
    return sinew.open_model(PENDULUM, dynamics="auto")  # the kernels `sinew eval` has


@pytest.fixture(scope="module")
def chain():
    return sinew.open_model(CHAIN)


def test_names_and_shapes_from_the_model(quail):
    assert quail.name == "quail_leg"
    assert quail.nq == len(quail.q_names) == 4
    assert "mass_matrix" in quail.kernels and "potential" in quail.kernels
    info = quail.kernel_info("mass_matrix")
    assert info["shape"] == (4, 4)
    assert info["row_names"] == quail.q_names
    assert quail.eval("mass_matrix", np.zeros(4)).shape == (4, 4)
    assert quail.p.shape == (quail.np,)


def test_eval_equals_the_programs_eval(pendulum):
    q = [0.1, -0.2]
    status, out, err = program("eval", PENDULUM, "potential_hessian", "--q", "0.1,-0.2", "--json")
    assert status == 0, err
    expected = np.array(json.loads(out)["value"])
    np.testing.assert_array_equal(pendulum.eval("potential_hessian", q), expected)


def test_parameters_by_name_and_by_set():
    m = sinew.open_model(PENDULUM, set={"K": 1e4})
    assert m.p[m.p_names.index("K")] == 1e4
    status, out, err = program("eval", PENDULUM, "potential", "--q", "0.1,0.2", "--set", "K=20000",
                               "--json")
    assert status == 0, err
    np.testing.assert_array_equal(m.eval("potential", [0.1, 0.2], p={"K": 2e4}),
                                  np.array(json.loads(out)["value"]).reshape(1, 1))


def test_batched_eval_equals_one_state_at_a_time(quail):
    rng = np.random.default_rng(1)
    Q = rng.uniform(-0.5, 0.5, size=(1000, quail.nq))
    M = quail.eval("mass_matrix", Q)
    assert M.shape == (1000, 4, 4)
    for i in (0, 517, 999):
        np.testing.assert_array_equal(M[i], quail.eval("mass_matrix", Q[i]))
    np.testing.assert_array_equal(M, np.transpose(M, (0, 2, 1)))  # symmetric
    # velocity kernels take qd of the same shape; one thread gives the same numbers
    QD = rng.uniform(-1, 1, size=Q.shape)
    h = quail.eval("bias", Q, qd=QD)
    np.testing.assert_array_equal(h, quail.eval("bias", Q, qd=QD, threads=1))
    np.testing.assert_array_equal(h[3], quail.eval("bias", Q[3], qd=QD[3]))


def test_errors_carry_the_programs_message(pendulum):
    status, _, err = program("eval", PENDULUM, "no_such_kernel", "--q", "0,0")
    assert status == 1
    with pytest.raises(sinew.UserError) as e:
        pendulum.eval("no_such_kernel", [0, 0])
    # the same message; its hint names the module's argument instead of the program's option
    assert str(e.value) == err.strip().replace("--dynamics on", 'dynamics="on"')
    assert 'with dynamics="on")' in str(e.value)
    with pytest.raises(sinew.UserError, match="q: give 2 coordinates"):
        pendulum.eval("potential", [0, 0, 0])
    with pytest.raises(sinew.UserError, match="no kernel parameter 'nope'"):
        pendulum.eval("potential", [0, 0], p={"nope": 1})
    status, _, err = program("check", "tests/error/no_such_file.yaml")
    with pytest.raises(sinew.UserError) as e:
        sinew.open_model("tests/error/no_such_file.yaml")
    assert status == 1 and str(e.value) == err.strip()
    assert issubclass(sinew.DomainError, sinew.Error)


def test_equilibrium_stability_and_sweep_are_the_programs_json(quail):
    r = quail.equilibrium()
    assert plain(r) == document("equilibrium", QUAIL, "--json")
    assert r["valid"] and r["coordinates"] == quail.q_names
    # a held length and a guess, spelled as the program reads them
    held = {"long": 0.175}
    guess = r["q"] + 0.01
    assert plain(quail.equilibrium(cable=held, guess=guess)) == document(
        "equilibrium", QUAIL, "--cable", "long=0.175", "--guess",
        ",".join(repr(x) for x in guess), "--json")

    q = ",".join(repr(x) for x in r["q"])
    s = quail.stability(r["q"], order="q2,q1,q3,q4", stiffness={"long": 1e4})
    assert plain(s) == document("stability", QUAIL, "--q", q, "--order", "q2,q1,q3,q4",
                                "--stiffness", "long=10000.0", "--json")
    assert s["coordinates"] == quail.q_names and s["order"].dtype.kind == "i"

    sweep = quail.sweep("r_d=0.002:0.003:3")
    assert plain(sweep) == document("sweep", QUAIL, "--vary", "r_d=0.002:0.003:3", "--json", "-")
    assert sweep["completed"] and len(sweep["points"]) > 1


def test_analysis_errors_carry_the_programs_message(quail):
    same_message(lambda: quail.equilibrium(cable={"nope": 0.1}),
                 "equilibrium", QUAIL, "--cable", "nope=0.1", "--json")
    same_message(lambda: quail.stability(np.zeros(4), order="1,1,2,3"),
                 "stability", QUAIL, "--q", "0,0,0,0", "--order", "1,1,2,3", "--json")
    same_message(lambda: quail.sweep("r_d=1:1:3"), "sweep", QUAIL, "--vary", "r_d=1:1:3", "--json", "-")
    bar = sinew.open_model(BAR)
    same_message(lambda: bar.simulate([0.0], [0.0, 0.1], contacts=["foot"]),
                 "simulate", BAR, "--t", "0.1", "--contacts", "foot", "--json")


def test_simulate_is_the_programs_run_with_the_joint_stops():
    expected = document("simulate", BAR, "--t", "1", "--dt", "0.25", "--json")
    bar = sinew.open_model(BAR)
    tr = bar.simulate([0.0], np.array(expected["t"]))
    assert plain(tr) == expected
    # the bar bounces on its lower stop until it is held there
    assert tr["completed"] and len(tr["stop_impacts"]) == 13
    assert tr["events"][0]["kind"] == "stop impact" and tr["events"][0]["side"] == "lower"
    assert tr["stop_impacts"][-1]["held"] and tr["held"][-1][0]["coordinate"] == "q1"


def test_dynamics_identities(chain):
    q, qd, tau = np.array([0.2, -0.4, 0.3]), np.array([0.5, -1.0, 0.7]), np.array([0.1, -0.2, 0.3])
    f = chain.forward_dynamics(q, qd=qd, tau=tau)
    M = chain.eval("mass_matrix", q)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    h = chain.eval("bias", q, qd=qd)[:, 0]
    np.testing.assert_allclose(M @ f["qdd"] + h, tau, rtol=0, atol=1e-12)
    inv = chain.inverse_dynamics(q, qd=qd, qdd=f["qdd"])
    assert inv["exact"], inv["message"]
    np.testing.assert_allclose(inv["tau"], tau, rtol=0, atol=1e-12)
    inv = chain.inverse_dynamics(q, qd=qd, qdd=f["qdd"], actuated=["q1", "q2", "q3"])
    np.testing.assert_allclose(inv["u"], tau, rtol=0, atol=1e-12)
    with pytest.raises(sinew.UserError, match="qdd: give 3 numbers"):
        chain.inverse_dynamics(q, qdd=[0, 0])


def test_simulate_conserves_energy(chain):
    t = np.linspace(0, 0.5, 11)
    tr = chain.simulate([0.2, -0.4, 0.3], t)
    assert tr["completed"], tr["message"]
    assert tr["q"].shape == (11, 3)
    np.testing.assert_array_equal(tr["t"], t)
    assert np.ptp(tr["energy"]) < 1e-7 * (1 + np.abs(tr["energy"]).max())


def test_verify_is_the_programs_report(pendulum):
    report = pendulum.verify(states=2)
    assert report["ok"] and report["model"] == "double_pendulum_plus"
    assert plain(report) == document("verify", PENDULUM, "--states", "2", "--json")
