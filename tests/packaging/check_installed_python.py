"""Run by the packaging check with PYTHONPATH=<prefix>/<python dir> and PREFIX=<prefix>: the package that
imports is the installed one, and it reads its URDFs from the prefix, never from the source or build tree."""
import os
import sys

import robossis as rb

prefix = os.path.realpath(os.environ["PREFIX"]) + os.sep
package = os.path.realpath(os.path.dirname(rb.__file__))
urdf = os.path.realpath(rb.default_robossis_urdf_path())
sigma7_urdf = os.path.realpath(rb.default_sigma7_urdf_path())
print("package", package)
print("urdf", urdf, sigma7_urdf)
failures = 0
for what, path in (("package", package), ("robossis.urdf", urdf), ("sigma7.urdf", sigma7_urdf)):
    if not (path + os.sep).startswith(prefix):
        print(f"FAIL {what} is not under the prefix {prefix}: {path}")
        failures += 1
model = rb.load_robossis()
ik = model.ik(model.home_position, model.home_rotation)
if not ik.ok:
    print("FAIL IK at home from the installed package:", ik)
    failures += 1
sys.exit(1 if failures else 0)
