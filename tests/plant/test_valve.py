"""ISO 6358 mass flow: choked, subsonic, laminar near equal pressures, reverse flow."""
import math

import pytest

from plant import ParameterError
from plant.valve import ValveParams, mass_flow

V = ValveParams()
C, B, X_LAM = V.sonic_conductance_m3_s_pa, V.critical_pressure_ratio, V.laminar_pressure_ratio


def flow(p_up, p_down, temperature=293.15):
    return mass_flow(p_up, p_down, temperature, C, B, X_LAM)


def test_choked_flow_matches_iso_6358_by_hand():
    # C = 0.39 dm^3/(s bar) = 3.9e-9 m^3/(s Pa), rho0 = 1.185 kg/m^3, p_u = 7 bar abs,
    # p_d = 1 bar (ratio 0.143 < b): mdot = 3.9e-9 * 1.185 * 7e5 = 3.23505e-3 kg/s
    assert flow(7e5, 1e5) == pytest.approx(3.23505e-3, rel=1e-9)
    # choked flow does not depend on the downstream pressure
    assert flow(7e5, 0.5e5) == flow(7e5, 2.0e5)


def test_choked_flow_scales_with_the_upstream_temperature():
    assert flow(7e5, 1e5, 4 * 293.15) == pytest.approx(flow(7e5, 1e5) / 2, rel=1e-12)


def test_subsonic_flow_matches_iso_6358_by_hand():
    # ratio 0.65, b = 0.3: psi = sqrt(1 - ((0.65 - 0.3) / 0.7)^2) = sqrt(0.75) = 0.866025
    assert flow(6e5, 3.9e5) == pytest.approx(3.9e-9 * 1.185 * 6e5 * math.sqrt(0.75), rel=1e-9)


def test_flow_is_continuous_at_the_critical_and_laminar_ratios():
    p_u = 5e5
    assert flow(p_u, p_u * B * (1 - 1e-9)) == pytest.approx(flow(p_u, p_u * B * (1 + 1e-9)),
                                                            rel=1e-6)
    assert flow(p_u, p_u * X_LAM * (1 - 1e-12)) == pytest.approx(
        flow(p_u, p_u * X_LAM * (1 + 1e-12)), rel=1e-6)


def test_flow_vanishes_linearly_at_equal_pressures_and_reverses():
    p_u = 5e5
    assert flow(p_u, p_u) == 0.0
    # laminar region: linear in the pressure drop, finite slope at equal pressures
    small = flow(p_u, p_u * (1 - 1e-4))
    assert flow(p_u, p_u * (1 - 2e-4)) == pytest.approx(2 * small, rel=1e-9)
    assert flow(3e5, 5e5) == pytest.approx(-flow(5e5, 3e5), rel=1e-12)


def test_flow_falls_monotonically_as_the_downstream_pressure_rises():
    values = [flow(7e5, p_d) for p_d in range(100_000, 700_001, 5_000)]
    assert all(a >= b for a, b in zip(values, values[1:]))
    assert values[-1] == 0.0


def test_invalid_valve_parameters_are_reported():
    with pytest.raises(ParameterError) as info:
        ValveParams(critical_pressure_ratio=0.5, laminar_pressure_ratio=0.4,
                    switching_time_s=0.0)
    assert [n for n, _ in info.value.problems] == ["laminar_pressure_ratio", "switching_time_s"]
