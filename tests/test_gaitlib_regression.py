"""Regression of gait costs: re-solve small problems and compare with stored reference costs.

The shipped library's hundreds of 11-knot gaits take hours together, so the suite re-solves
the same default problem (Lobatto collocation) at 7 knots and compares with costs recorded
from this code on the development machine (docs/benchmarks.md). A change of formulation, cost
or solver settings that moves a cost by more than the tolerance fails here; an intended change
updates the references (and bumps ``optimize.config.FORMULATION_VERSION`` if the library is
affected).
"""

import pytest

from optimize.config import GaitProblem
from optimize.solver import solve_gait

REFERENCE_COSTS = {0.0: 3690.97, 0.6: 3844.17}
"""Paper's cost (N^2 m^2 s) of the default problem at 7 knots, by speed (m/s)."""
KNOTS = 7  # at 6, the whole-swing toe motion is too coarse for a forward simulation within 1 cm
COST_TOLERANCE = 0.01  # relative: IPOPT stops at its tolerance (status 0) on every CPU
DENSE_TOLERANCE = 2e-3  # in each constraint's units; 7 knots interpolate coarsely


@pytest.mark.slow  # 20 to 30 s a solve; the default suite's small cold solve against its
# reference cost is tests/test_optimize_solve.py
@pytest.mark.parametrize("speed", sorted(REFERENCE_COSTS))
def test_cost_matches_the_reference(speed):
    gait = solve_gait(GaitProblem(speed_mps=speed, num_knots=KNOTS))
    assert gait.status == "solved", gait.solver_status
    assert "IPOPT status 0" in gait.solver_status
    assert gait.cost["total"] == pytest.approx(REFERENCE_COSTS[speed], rel=COST_TOLERANCE)
    assert gait.validation["worst_violation"] <= DENSE_TOLERANCE, gait.validation["max_violation"]
    assert gait.validation["forward_sim_deviation_m"] <= 0.01
