// Contact: Obb, sat_contact / sat_overlap (single and batch), BoneModel, PenaltyParameters and the
// penalty wrench of eq. 6-7 (compute_bone_contact).
#include <cstdint>
#include <vector>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/contact/bone_model.hpp"
#include "robossis/contact/obb.hpp"
#include "robossis/contact/penalty_force.hpp"
#include "robossis/contact/sat.hpp"

namespace robossis::python {
namespace {

Obb make_obb(const py::object& center, const py::object& rotation, const py::object& half_extents,
             const std::string& what) {
  const Vector3d c = vec3(center, (what + ".center").c_str());
  const Matrix3d R = mat3(rotation, (what + ".rotation").c_str());
  const Vector3d e = vec3(half_extents, (what + ".half_extents").c_str());
  return Obb::checked(c, R, e, what);
}

std::string obb_repr(const Obb& b) {
  return "Obb(center=" + fmt(b.center) + ", rotation=" + fmt_rot(b.rotation) + ", half_extents=" + fmt(b.half_extents) +
         ")";
}

// Batch input of one side: centers (N, 3), rotations (N, 3, 3), half_extents (N, 3), validated in Python
// for dtype/shape/contiguity/finiteness; rotations and extents > 0 are checked per row in the C++ loop.
struct BoxArrays {
  py::array_t<double, py::array::c_style> c, r, e;
};

BoxArrays box_arrays(const py::object& c, const py::object& r, const py::object& e, const char* side) {
  const std::string s(side);
  BoxArrays out{as_array(c, (s + "_centers").c_str(), {-1, 3}), as_array(r, (s + "_rotations").c_str(), {-1, 3, 3}),
                as_array(e, (s + "_half_extents").c_str(), {-1, 3})};
  const auto n = rows(out.c);
  ROBOSSIS_THROW_UNLESS(rows(out.r) == n && rows(out.e) == n, s << "_centers, " << s << "_rotations, " << s
                                                                << "_half_extents: expected the same N, got " << n
                                                                << ", " << rows(out.r) << ", " << rows(out.e));
  return out;
}

inline Obb box_at(const BoxArrays& b, py::ssize_t k) {
  Obb o;
  o.center = Eigen::Map<const Vector3d>(b.c.data() + 3 * k);
  o.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(b.r.data() + 9 * k);
  o.half_extents = Eigen::Map<const Vector3d>(b.e.data() + 3 * k);
  return o;
}

// Row check in the GIL-free loop; returns 0 if ok, 1 bad rotation, 2 bad extents.
inline int check_box(const Obb& o) noexcept {
  if (!is_rotation(o.rotation)) return 1;
  if (!(o.half_extents.array() > 0.0).all()) return 2;
  return 0;
}

[[noreturn]] void throw_bad_row(const BoxArrays& b, const char* side, py::ssize_t k, int what) {
  const Obb o = box_at(b, k);
  if (what == 1) validate_rotation(o.rotation, std::string(side) + "_rotations[" + std::to_string(k) + "]");
  ROBOSSIS_THROW_UNLESS(false, side << "_half_extents[" << k << "] = " << fmt(o.half_extents)
                                    << "; expected three values > 0 in m");
  throw InvalidArgument("unreachable");
}

}  // namespace

namespace {

void bind_obb(py::module_& m) {
  py::class_<Obb>(m, "Obb",
                  "Oriented box: center [m] (3,), rotation (3, 3) whose columns are the box axes, half_extents [m] "
                  "(3,) along those axes, all in one frame A.")
      .def(py::init(
               [](const py::object& c, const py::object& r, const py::object& e) { return make_obb(c, r, e, "obb"); }),
           "center"_a, "rotation"_a, "half_extents"_a,
           "Obb(center [m] (3,), rotation (3, 3) orthonormal det +1, half_extents [m] (3,) each > 0). ValueError "
           "names the bad argument.")
      .def_property_readonly(
          "center", [](const Obb& b) { return to_numpy<3>(b.center); }, "Box centre in frame A [m], numpy (3,).")
      .def_property_readonly(
          "rotation", [](const Obb& b) { return to_numpy(b.rotation); },
          "R_AO, numpy (3, 3): the box axes (columns) in frame A.")
      .def_property_readonly(
          "half_extents", [](const Obb& b) { return to_numpy<3>(b.half_extents); },
          "Half-lengths along the box axes [m], numpy (3,), each > 0.")
      .def("transformed", &Obb::transformed, "X_AB"_a, "This box (given in B) expressed in A through the Pose X_AB.")
      .def(
          "corners",
          [](const Obb& b) {
            py::array_t<double> out({8, 3});
            auto a = out.mutable_unchecked<2>();
            for (int k = 0; k < 8; ++k) {
              const Vector3d c = b.corner(k);
              for (int i = 0; i < 3; ++i) a(k, i) = c[i];
            }
            return out;
          },
          "The 8 corners [m], numpy (8, 3); bit b of row k selects the sign along local axis b.")
      .def(
          "contains",
          [](const Obb& b, const py::object& p, double tol) {
            return b.contains(vec3(p, "p"), finite_scalar(tol, "tol", "m"));
          },
          "p"_a, "tol"_a = 0.0, "True when point p [m] (3,) lies inside the box inflated by tol [m].")
      .def("__repr__", &obb_repr);
}

void bind_contact_types(py::module_& m) {
  py::class_<Contact>(
      m, "Contact",
      "Result of sat_contact(a, b) (not constructible from Python); vectors in the boxes' frame. normal "
      "points from a toward b, so the force on b is +k * depth * normal.")
      .def_readonly("colliding", &Contact::colliding, "True when the boxes overlap or touch.")
      .def_readonly("depth", &Contact::depth, "Minimum overlap [m] over the unit candidate axes (0 if not colliding).")
      .def_property_readonly(
          "normal", [](const Contact& c) { return to_numpy<3>(c.normal); },
          "Unit normal from a toward b, numpy (3,); zero when not colliding.")
      .def_property_readonly(
          "point", [](const Contact& c) { return to_numpy<3>(c.point); },
          "Contact point estimate [m], numpy (3,) (for torques); zero when not colliding.")
      .def_readonly("separation", &Contact::separation,
                    "When not colliding: gap [m] along the separating axis found (a lower bound on the distance).")
      .def_readonly(
          "axis", &Contact::axis,
          "Winning (or separating) axis: 0-2 faces of a, 3-5 faces of b, 6 + 3 i + j edge a_i x b_j; -1 none.")
      .def_property_readonly(
          "axis_kind", [](const Contact& c) { return to_string(c.axis_kind()); },
          "'face_a', 'face_b', 'edge' or 'none'.")
      .def("__repr__", [](const Contact& c) {
        std::ostringstream s;
        s << "Contact(colliding=" << (c.colliding ? "True" : "False") << ", depth=" << c.depth
          << ", normal=" << fmt(c.normal) << ", point=" << fmt(c.point) << ", axis=" << c.axis << ")";
        return s.str();
      });
}

void bind_sat(py::module_& m) {
  m.def(
      "sat_contact", [](const Obb& a, const Obb& b) { return sat_contact(a, b); }, "a"_a, "b"_a,
      "Separating-axis contact of two boxes in the same frame (paper eq. 3-5, Alg. 2): colliding flag, depth "
      "[m], normal (from a toward b), axis and contact point. Touching counts as colliding.");
  m.def(
      "sat_overlap", [](const Obb& a, const Obb& b) { return sat_overlap(a, b); }, "a"_a, "b"_a,
      "Boolean overlap test, equal to sat_contact(a, b).colliding (faster: early exit).");
  m.def(
      "sat_axis_overlaps",
      [](const Obb& a, const Obb& b) {
        double ov[15];
        sat_axis_overlaps(a, b, ov);
        py::array_t<double> out(15);
        std::copy(ov, ov + 15, out.mutable_data());
        return out;
      },
      "a"_a, "b"_a,
      "Overlap [m] on each of the 15 SAT axes, numpy (15,) (axis numbering as Contact.axis; +inf for a "
      "skipped near-parallel edge pair). For diagnostics.");
}

void bind_sat_batch_contact(py::module_& m) {
  m.def(
      "sat_contact_batch",
      [](const py::object& ac, const py::object& ar, const py::object& ae, const py::object& bc, const py::object& br,
         const py::object& be) {
        const BoxArrays A = box_arrays(ac, ar, ae, "a"), B = box_arrays(bc, br, be, "b");
        const py::ssize_t n = rows(A.c);
        ROBOSSIS_THROW_UNLESS(rows(B.c) == n, "sat_contact_batch: a has N = " << n << " boxes and b has N = "
                                                                              << rows(B.c) << "; expected the same N");
        py::array_t<bool> colliding(n);
        py::array_t<double> depth(n);
        py::array_t<double> normal({n, py::ssize_t(3)});
        bool* col = colliding.mutable_data();
        double* dep = depth.mutable_data();
        double* nor = normal.mutable_data();
        py::ssize_t bad = -1;
        int bad_what = 0;
        const char* bad_side = "a";
        {
          py::gil_scoped_release release;
          for (py::ssize_t k = 0; k < n; ++k) {
            const Obb a = box_at(A, k), b = box_at(B, k);
            const int wa = check_box(a), wb = wa ? 0 : check_box(b);
            if (wa || wb) {
              bad = k;
              bad_what = wa ? wa : wb;
              bad_side = wa ? "a" : "b";
              break;
            }
            const Contact c = sat_contact(a, b, SatOutput::kDepthNormal);
            col[k] = c.colliding;
            dep[k] = c.depth;
            nor[3 * k] = c.normal[0];
            nor[3 * k + 1] = c.normal[1];
            nor[3 * k + 2] = c.normal[2];
          }
        }
        if (bad >= 0) throw_bad_row(bad_side[0] == 'a' ? A : B, bad_side, bad, bad_what);
        return py::make_tuple(colliding, depth, normal);
      },
      "a_centers"_a, "a_rotations"_a, "a_half_extents"_a, "b_centers"_a, "b_rotations"_a, "b_half_extents"_a,
      "sat_contact over N pairs, looping in C++ with the GIL released. Inputs: float64 C-contiguous arrays, "
      "centers (N, 3) [m], rotations (N, 3, 3), half_extents (N, 3) [m] for boxes a and b. Returns "
      "(colliding (N,) bool, depth (N,) [m], normal (N, 3)), each row equal to sat_contact(a[k], b[k]). "
      "ValueError for a wrong shape/dtype, a non-contiguous array, NaN/Inf, a non-rotation or an extent <= 0 "
      "(the message names the array and row).");
}

void bind_sat_batch_overlap(py::module_& m) {
  m.def(
      "sat_overlap_batch",
      [](const py::object& ac, const py::object& ar, const py::object& ae, const py::object& bc, const py::object& br,
         const py::object& be) {
        const BoxArrays A = box_arrays(ac, ar, ae, "a"), B = box_arrays(bc, br, be, "b");
        const py::ssize_t n = rows(A.c);
        ROBOSSIS_THROW_UNLESS(rows(B.c) == n, "sat_overlap_batch: a has N = " << n << " boxes and b has N = "
                                                                              << rows(B.c) << "; expected the same N");
        py::array_t<bool> out(n);
        bool* o = out.mutable_data();
        py::ssize_t bad = -1;
        int bad_what = 0;
        const char* bad_side = "a";
        {
          py::gil_scoped_release release;
          for (py::ssize_t k = 0; k < n; ++k) {
            const Obb a = box_at(A, k), b = box_at(B, k);
            const int wa = check_box(a), wb = wa ? 0 : check_box(b);
            if (wa || wb) {
              bad = k;
              bad_what = wa ? wa : wb;
              bad_side = wa ? "a" : "b";
              break;
            }
            o[k] = sat_overlap(a, b);
          }
        }
        if (bad >= 0) throw_bad_row(bad_side[0] == 'a' ? A : B, bad_side, bad, bad_what);
        return out;
      },
      "a_centers"_a, "a_rotations"_a, "a_half_extents"_a, "b_centers"_a, "b_rotations"_a, "b_half_extents"_a,
      "sat_overlap over N pairs (GIL released); same inputs as sat_contact_batch; returns colliding (N,) bool.");
}

void bind_bone_model(py::module_& m) {
  py::class_<BoneModel>(m, "BoneModel",
                        "Bone fragments as boxes (paper Fig. 4): proximal boxes in the base frame {F}, distal boxes in "
                        "the moving-ring frame {M}.")
      .def(py::init([](std::vector<Obb> proximal, std::vector<Obb> distal) {
             return BoneModel::checked(std::move(proximal), std::move(distal));
           }),
           "proximal"_a, "distal"_a, "BoneModel(proximal: list[Obb] in {F}, distal: list[Obb] in {M}); each >= 1 box.")
      .def_static("default_femur", &BoneModel::default_femur,
                  "Default adult femur with a mid-shaft fracture (2 + 2 boxes; sizes are documented assumptions).")
      .def_property_readonly(
          "proximal", [](const BoneModel& b) { return b.proximal_F; }, "list[Obb], in {F}.")
      .def_property_readonly(
          "distal", [](const BoneModel& b) { return b.distal_M; }, "list[Obb], in {M}.")
      .def_property_readonly("pair_count", &BoneModel::pair_count, "Number of proximal x distal pairs.")
      .def("__repr__", [](const BoneModel& b) {
        return "BoneModel(" + std::to_string(b.proximal_F.size()) + " proximal boxes, " +
               std::to_string(b.distal_M.size()) + " distal boxes)";
      });
}

void bind_penalty_parameters(py::module_& m) {
  py::class_<PenaltyParameters>(m, "PenaltyParameters", "Penalty force parameters (paper eq. 6-7).")
      .def(py::init([](double k, double c, double ca) { return PenaltyParameters::checked(k, c, ca); }),
           "stiffness"_a = 1000.0, "damping"_a = 10.0, "angular_damping"_a = 0.0,
           "stiffness k [N/m] > 0, damping c [N s/m] >= 0, angular_damping [N m s/rad] >= 0 (paper: 1000, 10, 0).")
      .def_readonly("stiffness", &PenaltyParameters::stiffness, "Contact stiffness k [N/m] of eq. 6 (> 0).")
      .def_readonly("damping", &PenaltyParameters::damping,
                    "Linear damping c [N s/m] of eq. 7 on the ring velocity, applied only in contact (>= 0).")
      .def_readonly(
          "angular_damping", &PenaltyParameters::angular_damping,
          "Angular damping [N m s/rad] on the ring's angular velocity, in contact only (>= 0; not in the paper).")
      .def("__repr__", [](const PenaltyParameters& p) {
        std::ostringstream s;
        s << "PenaltyParameters(stiffness=" << p.stiffness << ", damping=" << p.damping
          << ", angular_damping=" << p.angular_damping << ")";
        return s.str();
      });
}

void bind_penalty_force(py::module_& m) {
  bind_penalty_parameters(m);
  py::class_<PairContact>(m, "PairContact",
                          "One proximal x distal box pair and its SAT result (frame {F}); an element of "
                          "BoneContactData.pairs.")
      .def_readonly("proximal", &PairContact::proximal, "Index into BoneModel.proximal.")
      .def_readonly("distal", &PairContact::distal, "Index into BoneModel.distal.")
      .def_readonly("contact", &PairContact::contact, "Contact (normal from the proximal toward the distal box).")
      .def("__repr__", [](const PairContact& p) {
        return "PairContact(proximal=" + std::to_string(p.proximal) + ", distal=" + std::to_string(p.distal) +
               ", colliding=" + (p.contact.colliding ? "True" : "False") + ")";
      });

  py::class_<BoneContactData>(
      m, "BoneContactData",
      "Result of compute_bone_contact (not constructible from Python): the wrench on the distal "
      "fragment in {F} (torque about the moving-ring centre) and every pair's contact.")
      .def_property_readonly(
          "force", [](const BoneContactData& d) { return to_numpy<3>(d.wrench_F.force); },
          "Eq. 7 force F_g = sum k d n - c v [N], numpy (3,).")
      .def_property_readonly(
          "torque", [](const BoneContactData& d) { return to_numpy<3>(d.wrench_F.torque); },
          "Torque [N m] about the ring centre, numpy (3,).")
      .def_property_readonly(
          "spring_force", [](const BoneContactData& d) { return to_numpy<3>(d.spring_F.force); },
          "Eq. 6 alone: sum k d n [N], numpy (3,).")
      .def_property_readonly(
          "spring_torque", [](const BoneContactData& d) { return to_numpy<3>(d.spring_F.torque); },
          "Torque of eq. 6 alone [N m], numpy (3,).")
      .def_property_readonly(
          "wrench_F", [](const BoneContactData& d) { return d.wrench_F; },
          "Wrench (eq. 7) on the distal fragment in {F}, torque about the ring centre (Wrench).")
      .def_property_readonly(
          "spring_F", [](const BoneContactData& d) { return d.spring_F; }, "Eq. 6 part alone, in {F} (Wrench).")
      .def_readonly("contact_count", &BoneContactData::contact_count, "Number of box pairs in contact.")
      .def_readonly("max_depth", &BoneContactData::max_depth,
                    "Penetration depth of the deepest pair [m] (0 without contact).")
      .def_readonly("pairs", &BoneContactData::pairs, "list[PairContact], index = proximal * n_distal + distal.")
      .def_readonly("distal_boxes", &BoneContactData::distal_F, "Distal boxes in {F} at this pose, list[Obb].")
      .def_property_readonly(
          "status", [](const BoneContactData& d) { return to_string(d.status); },
          "'ok', 'non-finite input' or 'size mismatch'.")
      .def("__repr__", [](const BoneContactData& d) {
        std::ostringstream s;
        s << "BoneContactData(contact_count=" << d.contact_count << ", max_depth=" << d.max_depth
          << ", force=" << fmt(d.wrench_F.force) << ", torque=" << fmt(d.wrench_F.torque) << ")";
        return s.str();
      });

  m.def(
      "compute_bone_contact",
      [](const BoneModel& bones, const py::object& position, const py::object& rotation,
         const py::object& linear_velocity, const py::object& angular_velocity, const PenaltyParameters& params) {
        const Pose X{vec3(position, "position"), rotation3(rotation, "rotation")};
        const Twist V{linear_velocity.is_none() ? Vector3d::Zero() : vec3(linear_velocity, "linear_velocity"),
                      angular_velocity.is_none() ? Vector3d::Zero() : vec3(angular_velocity, "angular_velocity")};
        BoneContactData data(bones);
        compute_bone_contact(bones, params, X, V, data);
        return data;
      },
      "bones"_a, "position"_a, "rotation"_a, "linear_velocity"_a = py::none(), "angular_velocity"_a = py::none(),
      "params"_a = PenaltyParameters{},
      "Contact and penalty wrench on the distal fragment (paper eq. 6-7) for the moving-ring pose X_FM = "
      "(position [m] (3,), rotation (3, 3)) and its twist in {F} (linear_velocity [m/s] (3,), angular_velocity "
      "[rad/s] (3,); default zero). Damping acts only while in contact. Returns BoneContactData.");
}

}  // namespace

void bind_contact(py::module_& m) {
  bind_obb(m);
  bind_contact_types(m);
  bind_sat(m);
  bind_sat_batch_contact(m);
  bind_sat_batch_overlap(m);
  bind_bone_model(m);
  bind_penalty_force(m);
}

}  // namespace robossis::python
