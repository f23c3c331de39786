"""DeviceCapabilities() declares nothing; sigma7_capabilities() gives the Sigma.7's figures (CHAI3D)."""
import robossis as rb


def test_neutral_capabilities_declare_nothing():
    c = rb.DeviceCapabilities()
    assert (c.max_force, c.max_torque, c.max_gripper_force) == (0.0, 0.0, 0.0)
    assert (c.max_linear_stiffness, c.max_linear_damping, c.workspace_radius) == (0.0, 0.0, 0.0)
    assert not (c.has_wrist or c.has_gripper) and c.button_count == 0


def test_sigma7_capabilities_figures():
    c = rb.sigma7_capabilities()
    assert c.name == "sigma.7"
    assert (c.max_force, c.max_torque, c.max_gripper_force) == (12.0, 0.2, 8.0)
    assert (c.max_linear_stiffness, c.max_angular_stiffness, c.max_linear_damping, c.max_angular_damping) == (
        4000.0, 1.0, 30.0, 0.07)
    assert (c.rated_rate_hz, c.workspace_radius, c.button_count) == (4000.0, 0.075, 1)
    assert rb.NullDevice().capabilities().max_force == 0.0


def test_a_python_device_without_capabilities_is_a_sigma7():
    class Bare(rb.HapticDevice):
        def read(self):
            return rb.DeviceReading(sequence=1, time=0.0)

        def write(self, command):
            return None

    c = Bare().capabilities()
    assert c.name == "python" and c.max_force == 12.0 and c.max_linear_stiffness == 4000.0
