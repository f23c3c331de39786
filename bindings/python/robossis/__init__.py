"""robossis: simulation of robot-assisted femur fracture surgery, scriptable from Python.

The Robossis 3-RRPS robot (load_robossis), the Sigma.7 haptic leader (load_sigma7), the OBB/SAT bone contact
(Obb, sat_contact, sat_contact_batch, BoneModel, compute_bone_contact), the robot with its bones (Scene,
load_robossis_scene) and the device interface (HapticDevice,
subclassable in Python). SI units everywhere (m, rad, s, N, N m); poses X_AB = pose of B in A; twists and
wrenches are [linear; angular]. Array inputs are float64 numpy arrays (or lists); bad input raises ValueError
naming the argument, a missing file FileNotFoundError. See docs/python.md.
"""

from . import _robossis
from ._robossis import *  # noqa: F401,F403

__version__ = _robossis.__version__

__all__ = [name for name in dir(_robossis) if not name.startswith("_")]
