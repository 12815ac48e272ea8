r"""The book's figures, drawn from the package's own numbers.

Each function computes what it shows with :mod:`rotors` and returns a
:class:`matplotlib.figure.Figure` (no global pyplot state), so a chapter draws a figure in one
line and the tests can call the same function and inspect what it drew. The computations the
figures draw are public elsewhere: the interpolations and rates in :mod:`rotors.quaternion`,
the measurements of chapter 10 in :mod:`rotors.book.compare`.
"""

from __future__ import annotations

from . import _style

from ._figures_choosing import drift_figure, readback_figure
from ._figures_plane import rotor_product, unit_circle, wrapped_angle
from ._figures_matrix import double_cover, gimbal_lock, matrix_to_quaternion_error
from ._figures_motion import (error_axes, gyro_integration, interpolation_plane,
                              interpolation_speed, short_path, small_angle_error, squad_rates)
from ._figures_sandwich import fourth_dimension_leak, left_right_turn, two_reflections
from ._figures_space import hamilton_cycle, space_split
from ._figures_two_planes import two_planes
from ._figures_plane_steps import first_order_spiral
from ._figures_perpendicular import perpendicular_turn
from ._figures_algebra import pure_products
from ._figures_matrix_columns import matrix_columns
from ._figures_exponential import exponential_series
from ._figures_rates import constant_rate_trails
from ._figures_turns import (cover_picture, double_cover_body, gimbal_axes, nose_paths,
                             turns_do_not_commute)

# The figures of each group of chapters live in a private module and are re-exported here
# under the book's names: only functions that return a Figure.
__all__ = ["unit_circle", "rotor_product", "wrapped_angle",
           "space_split", "hamilton_cycle",
           "fourth_dimension_leak", "left_right_turn", "two_reflections", "two_planes",
           "double_cover", "matrix_to_quaternion_error", "gimbal_lock",
           "interpolation_plane", "interpolation_speed", "short_path", "squad_rates",
           "small_angle_error", "gyro_integration", "error_axes",
           "readback_figure", "drift_figure",
           "turns_do_not_commute", "double_cover_body", "gimbal_axes", "nose_paths",
           "cover_picture", "first_order_spiral", "perpendicular_turn", "pure_products",
           "matrix_columns", "exponential_series",
           "constant_rate_trails"]

# Every figure is drawn for the light and the dark page at once: a transparent face and grey
# ink that reads on both (rotors.book._style.for_both_pages), like the animations.
for _name in __all__:
    globals()[_name] = _style.for_both_pages(globals()[_name])
del _name
