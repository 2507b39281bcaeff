"""rotkit: rotations exact to the last bits, with scipy.spatial.transform's interface.

`rotkit.Rotation`, `rotkit.Slerp` and `rotkit.RotationSpline` follow scipy's classes (scipy's
own tests run against them); `rotkit.extras` has rotkit's own uses (geodesic mean, median,
sample sets, smoothing, angular velocity from samples, Magnus integration, gimbal-lock
distance). `rotkit.RigidTransform` wraps rotkit's spatial displacements.
"""

from ._rotation import Rotation, Slerp
from ._spline import RotationSpline
from ._rigid import RigidTransform
from . import extras

__all__ = ["Rotation", "Slerp", "RotationSpline", "RigidTransform", "extras"]
__version__ = "0.1.0"
