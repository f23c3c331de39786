// Scene: the Robossis robot together with the bone model it holds, its default and its URDF loader.
#include <string>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/scene/load_robossis_scene.hpp"
#include "robossis/scene/scene.hpp"

namespace robossis::python {

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene",
                    "The Robossis robot (RobossisModel) and the bone model it holds (BoneModel: proximal boxes in "
                    "{F}, distal boxes in {M}). The haptic loop and the X-ray scene take a Scene; the kinematics "
                    "take the robot alone.")
      .def(py::init([](const RobossisModel& robot, const BoneModel& bones) {
             Scene s{robot, bones};
             s.validate();
             return s;
           }),
           "robot"_a, "bones"_a, "Scene(robot: RobossisModel, bones: BoneModel); ValueError naming the field.")
      .def_property_readonly(
          "robot", [](const Scene& s) { return s.robot; }, "The RobossisModel (a copy).")
      .def_property_readonly(
          "bones", [](const Scene& s) { return s.bones; }, "The BoneModel (a copy).")
      .def("__repr__", [](const Scene& s) {
        return "Scene(robot='" + s.robot.name + "', " + std::to_string(s.bones.proximal_F.size()) +
               " proximal boxes, " + std::to_string(s.bones.distal_M.size()) + " distal boxes)";
      });

  m.def(
      "default_scene",
      [](const std::string& layout) {
        ROBOSSIS_THROW_UNLESS(layout == "radial" || layout == "tangent",
                              "layout = '" << layout << "'; expected 'radial' or 'tangent'");
        return default_scene(layout == "radial" ? LegAxisLayout::kRadial : LegAxisLayout::kTangent);
      },
      "layout"_a = "radial",
      "make_robossis_model(layout) holding BoneModel.default_femur(): the documented default scene built in code.");
  m.def(
      "load_robossis_scene",
      [](const py::object& path) {
        const std::string p = path.is_none() ? default_robossis_urdf_path() : path_string(path, "path");
        set_last_path(p);
        Scene scene = load_robossis_scene(p);
        set_last_path("");
        return scene;
      },
      "path"_a = py::none(),
      "Load the robot and its bones from a URDF file (None: the bundled urdf/robossis.urdf). FileNotFoundError "
      "when the file does not exist; ValueError naming the element for malformed content.");
  m.def(
      "load_robossis_scene_from_string",
      [](const std::string& xml, const std::string& source) { return load_robossis_scene_from_string(xml, source); },
      "xml"_a, "source"_a = "<string>",
      "Load the robot and its bones from URDF text; ValueError for malformed content.");
}

}  // namespace robossis::python
