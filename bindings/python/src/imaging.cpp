// Imaging: XrayScene (analytic primitives), CArm (source-detector geometry, views, projection),
// render_fluoroscopy (Beer-Lambert, GIL released) -> (H, W) float32 numpy, the Robossis X-ray scene and PNG I/O.
#include <sstream>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/imaging/carm.hpp"
#include "robossis/imaging/fluoroscopy_render.hpp"
#include "robossis/imaging/png_io.hpp"
#include "robossis/imaging/robossis_xray_scene.hpp"
#include "robossis/imaging/xray_scene.hpp"

namespace robossis::python {
namespace {

double mu_arg(double mu) {
  ROBOSSIS_THROW_UNLESS(std::isfinite(mu) && mu >= 0, "mu = " << mu << " 1/m; expected a finite value >= 0");
  return mu;
}

py::array_t<float> image_to_numpy(const FluoroImage& img) {
  py::array_t<float> out({static_cast<py::ssize_t>(img.rows()), static_cast<py::ssize_t>(img.cols())});
  std::copy(img.data(), img.data() + img.size(), out.mutable_data());
  return out;
}

}  // namespace

namespace {

void bind_xray_scene(py::module_& m) {
  py::class_<XrayScene>(m, "XrayScene",
                        "X-ray scene of analytic primitives with linear attenuation mu [1/m] (world frame, m). Each "
                        "add_* returns the primitive's index (for set_pose / set_mu).")
      .def(py::init<>(), "An empty scene.")
      .def(
          "add_box",
          [](XrayScene& s, const py::object& c, const py::object& R, const py::object& e, double mu) {
            return s.add_box(vec3(c, "center"), rotation3(R, "rotation"), vec3(e, "half_extents"), mu_arg(mu));
          },
          "center"_a, "rotation"_a, "half_extents"_a, "mu"_a,
          "Box: center [m] (3,), rotation (3, 3), half_extents [m] (3,), mu [1/m].")
      .def(
          "add_ellipsoid",
          [](XrayScene& s, const py::object& c, const py::object& R, const py::object& r, double mu) {
            return s.add_ellipsoid(vec3(c, "center"), rotation3(R, "rotation"), vec3(r, "radii"), mu_arg(mu));
          },
          "center"_a, "rotation"_a, "radii"_a, "mu"_a,
          "Ellipsoid: center [m] (3,), rotation (3, 3), radii [m] (3,) along its axes, mu [1/m].")
      .def(
          "add_cylinder",
          [](XrayScene& s, const py::object& c, const py::object& R, double radius, double half_length, double mu) {
            return s.add_cylinder(vec3(c, "center"), rotation3(R, "rotation"), radius, half_length, mu_arg(mu));
          },
          "center"_a, "rotation"_a, "radius"_a, "half_length"_a, "mu"_a,
          "Cylinder along the local z axis: center [m] (3,), rotation (3, 3), radius [m], half_length [m], mu [1/m].")
      .def(
          "add_capsule",
          [](XrayScene& s, const py::object& c, const py::object& R, double radius, double half_length, double mu) {
            return s.add_capsule(vec3(c, "center"), rotation3(R, "rotation"), radius, half_length, mu_arg(mu));
          },
          "center"_a, "rotation"_a, "radius"_a, "half_length"_a, "mu"_a,
          "Capsule (cylinder with hemispherical caps) along local z: radius, half_length of the cylinder part [m].")
      .def(
          "add_cylinder_between",
          [](XrayScene& s, const py::object& p0, const py::object& p1, double radius, double mu) {
            return s.add_cylinder_between(vec3(p0, "p0"), vec3(p1, "p1"), radius, mu_arg(mu));
          },
          "p0"_a, "p1"_a, "radius"_a, "mu"_a, "Cylinder from p0 to p1 [m] with radius [m].")
      .def(
          "set_pose",
          [](XrayScene& s, const IntArg& i, const py::object& c, const py::object& R) {
            s.set_pose(int_value<std::size_t>(i, "index"), vec3(c, "center"), rotation3(R, "rotation"));
          },
          "index"_a, "center"_a, "rotation"_a,
          "Move primitive `index`: new center [m] (3,) and rotation (3, 3) in the world frame.")
      .def(
          "set_mu",
          [](XrayScene& s, const IntArg& i, double mu) { s.set_mu(int_value<std::size_t>(i, "index"), mu_arg(mu)); },
          "index"_a, "mu"_a, "Change the attenuation mu [1/m] (finite, >= 0; 0 hides it) of primitive `index`.")
      .def("__len__", &XrayScene::size, "Number of primitives in the scene.")
      .def("__repr__", [](const XrayScene& s) { return "XrayScene(" + std::to_string(s.size()) + " primitives)"; });
}

void bind_carm(py::module_& m) {
  py::class_<CArm>(m, "CArm",
                   "Virtual C-arm: point source and flat detector rotating about the isocenter. Distances in m; "
                   "angles in rad; pixel (0, 0) is the corner of the first pixel, the isocenter projects to "
                   "(pixels/2, pixels/2) at zero translation.")
      .def(py::init([](double sid, double sod, double size, const IntArg& pixels, const py::object& iso) {
             return CArm(sid, sod, size, int_value<int>(pixels, "pixels", 1, 16384), vec3(iso, "isocenter"));
           }),
           "source_to_detector"_a = 1.0, "source_to_isocenter"_a = 0.6, "detector_size"_a = 0.3, "pixels"_a = 512,
           "isocenter"_a = py::make_tuple(0.0, 0.0, 0.0),
           "CArm(source_to_detector [m], source_to_isocenter [m] (< SID), detector_size [m], pixels, isocenter [m] "
           "(3,)).")
      .def(
          "set_angles",
          [](CArm& c, double orbital, double angular) {
            c.set_angles(finite_scalar(orbital, "orbital", "rad"), finite_scalar(angular, "angular", "rad"));
          },
          "orbital"_a, "angular"_a, "Orbital and angular rotation [rad] about the isocenter.")
      .def(
          "set_view", [](CArm& c, const std::string& v) { c.set_view(v); }, "view"_a,
          "Standard view: 'ap' (orbital = angular = 0, beam along +y_W) or 'lateral' (orbital = +pi/2, beam along "
          "-x_W).")
      .def(
          "set_isocenter", [](CArm& c, const py::object& p) { c.set_isocenter(vec3(p, "isocenter")); }, "isocenter"_a,
          "World point [m] (3,) the C-arm rotates about at zero translation.")
      .def(
          "set_translation", [](CArm& c, const py::object& t) { c.set_translation(vec3(t, "translation")); },
          "translation"_a,
          "Translation of the whole C-arm in the world frame [m] (3,): the rotation centre becomes isocenter + "
          "translation.")
      .def(
          "project",
          [](const CArm& c, const py::object& p) {
            const Projection pr = c.project(vec3(p, "point"));
            return py::make_tuple(pr.u, pr.v, pr.depth);
          },
          "point"_a, "Project a world point [m] (3,): (u, v) [pixels] and depth [m] from the source (<= 0: behind).")
      .def_property_readonly("pixels", &CArm::pixels, "Detector resolution N [pixels]; images are (N, N).")
      .def_property_readonly("source_to_detector", &CArm::source_to_detector, "Source-to-detector distance SID [m].")
      .def_property_readonly("source_to_isocenter", &CArm::source_to_isocenter, "Source-to-isocenter distance SOD [m].")
      .def_property_readonly("detector_size", &CArm::detector_size, "Side length of the square detector [m].")
      .def_property_readonly("magnification", &CArm::magnification,
                             "SID / SOD: the magnification of a point at the isocenter.")
      .def_property_readonly("orbital", &CArm::orbital,
                             "Orbital angle [rad]: the C turning in its track about z_W (+pi/2: lateral).")
      .def_property_readonly("angular", &CArm::angular, "Angular (cranio-caudal) tilt [rad] of the whole C about x_W.")
      .def_property_readonly(
          "rotation", [](const CArm& c) { return to_numpy(c.rotation()); },
          "R_WC, numpy (3, 3): columns x_C (u), y_C (v) and z_C (central ray) in the world frame.")
      .def_property_readonly(
          "source_position", [](const CArm& c) { return to_numpy<3>(c.source_position()); },
          "X-ray source position in the world frame [m], numpy (3,).")
      .def_property_readonly(
          "beam_direction", [](const CArm& c) { return to_numpy<3>(c.beam_direction()); },
          "Central-ray direction z_C (source to detector) in the world frame, unit numpy (3,).")
      .def("__repr__", [](const CArm& c) {
        std::ostringstream s;
        s << "CArm(source_to_detector=" << c.source_to_detector() << ", source_to_isocenter=" << c.source_to_isocenter()
          << ", detector_size=" << c.detector_size() << ", pixels=" << c.pixels() << ", orbital=" << c.orbital()
          << ", angular=" << c.angular() << ")";
        return s.str();
      });
}

void bind_fluoroscopy(py::module_& m) {
  m.def(
      "render_fluoroscopy",
      [](const XrayScene& scene, const CArm& carm) {
        FluoroImage img;
        {
          py::gil_scoped_release release;
          render_fluoroscopy(scene, carm, img);
        }
        return image_to_numpy(img);
      },
      "scene"_a, "carm"_a,
      "Beer-Lambert X-ray image I/I0 in (0, 1], numpy (pixels, pixels) float32 (row = v, column = u); GIL released.");

  m.def(
      "robossis_xray_scene",
      [](const Scene& scene, const py::object& position, const py::object& rotation, bool robot) {
        RobossisXrayOptions o;
        o.robot = robot;
        const Pose X{position.is_none() ? scene.robot.home_position : vec3(position, "position"),
                     rotation.is_none() ? scene.robot.home_rotation : rotation3(rotation, "rotation")};
        return build_robossis_xray_scene(scene, X, o);
      },
      "scene"_a, "position"_a = py::none(), "rotation"_a = py::none(), "robot"_a = true,
      "X-ray scene of the thigh, both bone fragments (distal at the moving-ring pose X_FM = (position, rotation), "
      "default home) and, with robot=True, the rings, pins and legs.");

  m.def(
      "write_png",
      [](const py::object& path, const py::object& image, const IntArg& depth, bool invert) {
        const int bit_depth = int_value<int>(depth, "bit_depth", 8, 16);
        ROBOSSIS_THROW_UNLESS(bit_depth == 8 || bit_depth == 16, "bit_depth = " << bit_depth << "; expected 8 or 16");
        const std::string p = path_string(path, "path");
        ROBOSSIS_THROW_UNLESS(py::isinstance<py::array>(image), "image: expected a 2-D float32 or float64 numpy array");
        py::array a = py::reinterpret_borrow<py::array>(image);
        ROBOSSIS_THROW_UNLESS(a.ndim() == 2, "image: expected a 2-D array, got " << shape_string(a));
        auto f = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
        ROBOSSIS_THROW_UNLESS(static_cast<bool>(f), "image: expected numeric values, got " << dtype_string(a));
        PngWriteOptions o;
        o.bit_depth = bit_depth == 8 ? PngBitDepth::k8 : PngBitDepth::k16;
        o.invert = invert;
        set_last_path(p);
        write_png(p, f.data(), static_cast<std::size_t>(f.shape(0)), static_cast<std::size_t>(f.shape(1)), o);
        set_last_path("");
      },
      "path"_a, "image"_a, "bit_depth"_a = 8, "invert"_a = false,
      "Write a 2-D numpy image (H, W) with values in [0, 1] (float32 or float64) as an 8- or 16-bit grayscale PNG; "
      "invert=True writes 1 - value.");
  m.def(
      "read_png",
      [](const py::object& path) {
        const std::string p = path_string(path, "path");
        set_last_path(p);
        const FluoroImage img = read_png_image(p);
        set_last_path("");
        return image_to_numpy(img);
      },
      "path"_a, "Read a grayscale PNG as float32 (H, W) in [0, 1].");
}

}  // namespace

void bind_imaging(py::module_& m) {
  bind_xray_scene(m);
  bind_carm(m);
  bind_fluoroscopy(m);
}

}  // namespace robossis::python
