"""The fixed-step integrators against an analytic solution, and the kernel against rk4_step."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from plant import PlantParams
from plant.integrator import IntegratorParams, euler_step, rk4_step
from plant.system import N_ODE, ODE_START, ODE_STOP, initial_state, pack_params, tick_kernel, vector_field

# damped oscillator x'' + 2 zeta w x' + w^2 x = 0, w = 20 rad/s, zeta = 0.1
A = np.array([[0.0, 1.0], [-400.0, -4.0]])
X0 = np.array([1.0, 0.0])


def linear(t, x):
    return A @ x


def integrate(stepper, h, duration=1.0):
    x = X0.copy()
    for k in range(int(round(duration / h))):
        x = stepper(linear, k * h, x, h)
    return x


def test_rk4_matches_the_matrix_exponential():
    exact = expm(A * 1.0) @ X0
    assert integrate(rk4_step, 1e-4) == pytest.approx(exact, abs=1e-11)


def test_rk4_matches_scipy_on_the_linear_case():
    reference = solve_ivp(linear, (0.0, 1.0), X0, method="DOP853", rtol=1e-12, atol=1e-12)
    assert integrate(rk4_step, 1e-3) == pytest.approx(reference.y[:, -1], abs=1e-7)


@pytest.mark.parametrize("stepper, order", [(rk4_step, 4), (euler_step, 1)])
def test_convergence_order(stepper, order):
    exact = expm(A * 1.0) @ X0
    coarse = np.linalg.norm(integrate(stepper, 2e-3 if order == 4 else 1e-4) - exact)
    fine = np.linalg.norm(integrate(stepper, 1e-3 if order == 4 else 0.5e-4) - exact)
    assert np.log2(coarse / fine) == pytest.approx(order, abs=0.3)


def test_one_kernel_substep_is_rk4_step_on_the_plant_vector_field():
    params = PlantParams(integrator=IntegratorParams(substeps=1))
    packed = pack_params(params)
    state = initial_state(params, 0.1)
    state[ODE_START + 1] = 0.5  # moving
    dt = 1e-4
    # the pressure loop sees an error beyond its deadband on both muscles: fill 1, exhaust 2
    command_pa = 1e5

    def field(t, x):
        out = np.empty(N_ODE)
        vector_field(x, 1.0, -1.0, packed, out, 0.0)
        return out

    expected = rk4_step(field, 0.0, state[ODE_START:ODE_STOP].copy(), dt)
    tick_kernel(state, command_pa, packed, dt, 0.0)
    np.testing.assert_allclose(state[ODE_START:ODE_STOP], expected, rtol=1e-13, atol=1e-13)
    assert tuple(state[[9, 10]]) == (1.0, -1.0)


def test_invalid_integrator_parameters_are_reported():
    from plant import ParameterError
    with pytest.raises(ParameterError) as info:
        IntegratorParams(method="rk45", substeps=0)
    assert [n for n, _ in info.value.problems] == ["method", "substeps"]
