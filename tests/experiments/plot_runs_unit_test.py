#!/usr/bin/python3
"""Unit tests of scripts/plot_runs.py's geometry on hand-made lanes: the
lateral position (distance of the ego centre from the road's right edge),
the distance driven, gaps inside junctions, and which gap panels exist."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import plot_runs  # noqa: E402

# Two 3.2 m lanes of edge e heading +x; lane 0 (rightmost) centred at y = -4.8,
# lane 1 at y = -1.6: centres 1.6 m and 4.8 m from the right edge.
LANES = {
    "e_0": (np.array([[0.0, -4.8], [100.0, -4.8]]), 1.6),
    "e_1": (np.array([[0.0, -1.6], [100.0, -1.6]]), 4.8),
    ":j_0": (np.array([[100.0, -4.8], [110.0, -10.0]]), 1.6),
}


def trace(xs, ys, lanes):
    return {plot_runs.X: np.array(xs, float), plot_runs.Y: np.array(ys, float), "_lanes": lanes}


class LateralPosition(unittest.TestCase):
    def test_lane_centre_and_offset_left_positive(self):
        d, lat = plot_runs.route_profile(trace([0, 10, 20], [-4.8, -4.3, -1.6], ["e_0", "e_0", "e_1"]), LANES)
        np.testing.assert_allclose(d, [0.0, np.hypot(10, 0.5), np.hypot(10, 0.5) + np.hypot(10, 2.7)])
        np.testing.assert_allclose(lat, [1.6, 2.1, 4.8])  # 0.5 m left of lane 0's centre

    def test_before_a_lanes_start_the_offset_is_perpendicular(self):
        # 2 m before lane e_0 starts, on its centre line extended: offset 0, not 2 m.
        _, lat = plot_runs.route_profile(trace([-2.0], [-4.8], ["e_0"]), LANES)
        np.testing.assert_allclose(lat, [1.6])

    def test_a_lane_change_is_a_step_of_one_lane_width(self):
        _, lat = plot_runs.route_profile(trace([0, 1], [-4.8, -1.6], ["e_0", "e_1"]), LANES)
        self.assertAlmostEqual(lat[1] - lat[0], 3.2)

    def test_no_lateral_position_inside_a_junction_or_off_lane(self):
        _, lat = plot_runs.route_profile(trace([100, 105, 50], [-4.8, -7.0, -30.0], [":j_0", ":j_0", ""]), LANES)
        self.assertTrue(np.all(np.isnan(lat)))


class GapPanels(unittest.TestCase):
    def test_only_kinds_with_a_finite_gap_have_a_panel(self):
        runs = [{"trace": {plot_runs.GAP_VEHICLE: np.array([5.0, 6.0]),
                           plot_runs.GAP_PEDESTRIAN: np.array([np.nan, np.nan])}}]
        self.assertTrue(plot_runs.has_gap(runs, plot_runs.GAP_VEHICLE))
        self.assertFalse(plot_runs.has_gap(runs, plot_runs.GAP_PEDESTRIAN))
        self.assertFalse(plot_runs.has_gap(runs, plot_runs.GAP_CYCLIST))
        self.assertTrue(plot_runs.has_gap(runs))


if __name__ == "__main__":
    unittest.main()
