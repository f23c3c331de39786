// Robossis 3-RRPS robot: loader, model, IK/FK (single and batch), Jacobians, statics, conditioning,
// workspace and assembly modes. The C++ free functions ik(model, ...) etc. are bound as model methods.
#include <sstream>
#include <vector>

#include "bindings.hpp"
#include "common.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/robot.hpp"

namespace robossis::python {
namespace {

py::list leg_status_list(const std::array<LegStatus, 3>& legs) {
  py::list out;
  for (const LegStatus& l : legs) out.append(py::make_tuple(to_string(l.joint), l.excess));
  return out;
}

py::array_t<double> rows3(const std::array<Vector3d, 3>& v) {
  py::array_t<double> out({3, 3});
  auto a = out.mutable_unchecked<2>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = v[static_cast<std::size_t>(i)][j];
  return out;
}

py::array_t<double> range_array(const RobossisModel& m, JointRange Leg::*member) {
  py::array_t<double> out({3, 2});
  auto a = out.mutable_unchecked<2>();
  for (int i = 0; i < 3; ++i) {
    const JointRange& r = m.legs[static_cast<std::size_t>(i)].*member;
    a(i, 0) = r.lower;
    a(i, 1) = r.upper;
  }
  return out;
}

std::string path_arg(const py::object& path) {
  if (path.is_none()) return default_robossis_urdf_path();
  return path_string(path, "path");
}

}  // namespace

namespace {

void bind_kinematics_results(py::module_& m) {
  py::class_<IkResult>(m, "IkResult",
                       "Closed-form IK of Robossis for one moving-ring pose X_FM (returned by RobossisModel.ik).")
      .def_property_readonly("ok", &IkResult::ok, "True when every joint is within its limits.")
      .def_property_readonly(
          "status", [](const IkResult& r) { return to_string(r.status); },
          "'ok', 'joint limit', 'degenerate leg (zero length)' or 'invalid input (non-finite pose)'.")
      .def_property_readonly(
          "lengths", [](const IkResult& r) { return to_numpy<3>(r.lengths); }, "d_i [m] pivot to pivot, numpy (3,).")
      .def_property_readonly(
          "angles", [](const IkResult& r) { return to_numpy<3>(r.angles); }, "Active angles theta_i [rad], numpy (3,).")
      .def_property_readonly(
          "passive_angles", [](const IkResult& r) { return to_numpy<3>(r.passive_angles); },
          "Passive U-joint angles psi_i [rad], numpy (3,).")
      .def_property_readonly(
          "cone_angles", [](const IkResult& r) { return to_numpy<3>(r.cone_angles); },
          "Spherical-joint cone angles kappa_i [rad], numpy (3,).")
      .def_property_readonly(
          "spherical_centers", [](const IkResult& r) { return rows3(r.spherical_centers); },
          "B_i in {F} [m], numpy (3, 3), row i = B_i.")
      .def_property_readonly(
          "q", [](const IkResult& r) { return to_numpy<6>(r.q()); },
          "Active joints (d1, theta1, d2, theta2, d3, theta3), numpy (6,) (the Jacobian's row order).")
      .def_property_readonly("failed_leg", &IkResult::failed_leg,
                             "Index 0..2 of the first leg out of limits, -1 if none.")
      .def_property_readonly(
          "legs", [](const IkResult& r) { return leg_status_list(r.legs); },
          "Per leg (first violated joint name or 'none', excess [m or rad]).")
      .def("__repr__", [](const IkResult& r) {
        return std::string("IkResult(ok=") + (r.ok() ? "True" : "False") + ", status='" + to_string(r.status) +
               "', lengths=" + fmt(r.lengths) + ", angles=" + fmt(r.angles) +
               ", passive_angles=" + fmt(r.passive_angles) + ")";
      });

  py::class_<FkResult>(m, "FkResult",
                       "Numerical FK of Robossis (Newton / Levenberg-Marquardt on the passive angles); returned "
                       "by RobossisModel.fk.")
      .def_property_readonly("ok", &FkResult::ok, "True when converged and every joint is within its limits.")
      .def_property_readonly(
          "status", [](const FkResult& r) { return to_string(r.status); },
          "'converged', 'joint limit', 'max iterations', 'singular' or 'invalid input'.")
      .def_property_readonly(
          "position", [](const FkResult& r) { return to_numpy<3>(r.position); }, "P of {M} in {F} [m], numpy (3,).")
      .def_property_readonly(
          "rotation", [](const FkResult& r) { return to_numpy(r.rotation); }, "R of {M} in {F}, numpy (3, 3).")
      .def_property_readonly(
          "pose",
          [](const FkResult& r) {
            return Pose{r.position, r.rotation};
          },
          "X_FM as a Pose.")
      .def_property_readonly(
          "passive_angles", [](const FkResult& r) { return to_numpy<3>(r.passive_angles); },
          "psi_i [rad], numpy (3,); pass as `seed` for the next call (warm start).")
      .def_property_readonly(
          "spherical_centers", [](const FkResult& r) { return rows3(r.spherical_centers); },
          "B_i in {F} [m], numpy (3, 3).")
      .def_readonly("iterations", &FkResult::iterations, "Accepted Newton / LM steps.")
      .def_readonly("residual", &FkResult::residual, "max_ij | |B_i - B_j| - l_ij | [m] at the returned pose.")
      .def_readonly("seed_distance", &FkResult::seed_distance,
                    "max_i |wrap(psi_i - seed_i)| [rad]; a large jump suggests an assembly-branch switch.")
      .def_property_readonly(
          "legs", [](const FkResult& r) { return leg_status_list(r.legs); },
          "Per leg (first violated joint name or 'none', excess).")
      .def("__repr__", [](const FkResult& r) {
        std::ostringstream s;
        s << "FkResult(ok=" << (r.ok() ? "True" : "False") << ", status='" << to_string(r.status)
          << "', position=" << fmt(r.position) << ", iterations=" << r.iterations << ", residual=" << r.residual << ")";
        return s.str();
      });
}

void bind_workspace_results(py::module_& m) {
  py::class_<Conditioning>(m, "Conditioning",
                           "Singular values of the dimensionally homogeneous Jacobian J_h at a pose (returned by "
                           "RobossisModel.conditioning).")
      .def_readonly("sigma_min", &Conditioning::sigma_min,
                    "Smallest singular value (unitless); -> 0 at a Type-II singularity.")
      .def_readonly("sigma_max", &Conditioning::sigma_max, "Largest singular value of J_h (unitless).")
      .def_readonly("condition", &Conditioning::condition, "sigma_max / sigma_min (inf when singular).")
      .def_readonly("singular", &Conditioning::singular,
                    "Singularity flag (sigma_min < 1e-3 or condition > 1e3 by default).")
      .def("__repr__", [](const Conditioning& c) {
        std::ostringstream s;
        s << "Conditioning(sigma_min=" << c.sigma_min << ", sigma_max=" << c.sigma_max << ", condition=" << c.condition
          << ", singular=" << (c.singular ? "True" : "False") << ")";
        return s.str();
      });

  py::class_<WorkspaceReport>(
      m, "WorkspaceReport",
      "Joint-limit workspace around home: per-axis ranges (x, y, z [m]; rx, ry, rz [rad]) and the "
      "reachable fraction of the 6-D box they span (returned by RobossisModel.workspace_report).")
      .def_property_readonly(
          "lower", [](const WorkspaceReport& r) { return to_numpy<6>(Eigen::Map<const Vector6d>(r.lower.data())); },
          "Per-axis minimum offset from home, numpy (6,), <= 0.")
      .def_property_readonly(
          "upper", [](const WorkspaceReport& r) { return to_numpy<6>(Eigen::Map<const Vector6d>(r.upper.data())); },
          "Per-axis maximum offset from home, numpy (6,), >= 0.")
      .def_readonly("home_reachable", &WorkspaceReport::home_reachable,
                    "True when the home pose is within every joint limit; otherwise nothing else was measured.")
      .def_readonly("samples", &WorkspaceReport::samples, "Random samples drawn for the fraction.")
      .def_readonly("reachable", &WorkspaceReport::reachable, "Samples within every joint limit.")
      .def_readonly("reachable_fraction", &WorkspaceReport::reachable_fraction, "reachable / samples.")
      .def("__repr__", [](const WorkspaceReport& r) {
        std::ostringstream s;
        s << "WorkspaceReport(lower=" << fmt(Eigen::Map<const Vector6d>(r.lower.data()))
          << ", upper=" << fmt(Eigen::Map<const Vector6d>(r.upper.data()))
          << ", reachable_fraction=" << r.reachable_fraction << ")";
        return s.str();
      });

  py::class_<AssemblyMode>(m, "AssemblyMode",
                           "One real assembly mode (FK solution) for given actuated joints; an element of the list "
                           "RobossisModel.assembly_modes returns.")
      .def_property_readonly(
          "position", [](const AssemblyMode& a) { return to_numpy<3>(a.position); },
          "Position P of {M} in {F} [m] in this mode, numpy (3,).")
      .def_property_readonly(
          "rotation", [](const AssemblyMode& a) { return to_numpy(a.rotation); },
          "Rotation R_FM in this mode, numpy (3, 3).")
      .def_property_readonly(
          "passive_angles", [](const AssemblyMode& a) { return to_numpy<3>(a.passive_angles); },
          "psi_i [rad] wrapped to (-pi, pi], numpy (3,).")
      .def_readonly("residual", &AssemblyMode::residual, "Closure residual [m], as FkResult.residual.")
      .def_readonly("within_limits", &AssemblyMode::within_limits,
                    "True when the passive angles psi and the spherical cone angles are within their limits.")
      .def("__repr__", [](const AssemblyMode& a) {
        return "AssemblyMode(position=" + fmt(a.position) + ", passive_angles=" + fmt(a.passive_angles) +
               ", within_limits=" + (a.within_limits ? "True" : "False") + ")";
      });
}

void bind_robossis_model_geometry(py::class_<RobossisModel>& c) {
  c.def_property_readonly(
       "name", [](const RobossisModel& r) { return r.name; },
       "Model name: the URDF <robot name>, or 'robossis' / 'robossis_tangent_axes' from make_robossis_model.")
      .def_property_readonly(
          "home_position", [](const RobossisModel& r) { return to_numpy<3>(r.home_position); },
          "P0 of {M} in {F} [m], numpy (3,).")
      .def_property_readonly(
          "home_rotation", [](const RobossisModel& r) { return to_numpy(r.home_rotation); },
          "Home rotation R0 = R_FM0, numpy (3, 3).")
      .def_property_readonly("home", &RobossisModel::home, "Home pose X_FM0 as a Pose.")
      .def_property_readonly(
          "base_anchors", [](const RobossisModel& r) { return to_numpy(r.base_anchors()); },
          "numpy (3, 3), row i = A_i (universal-joint centre) in {F} [m].")
      .def_property_readonly(
          "platform_anchors", [](const RobossisModel& r) { return to_numpy(r.platform_anchors()); },
          "numpy (3, 3), row i = b_i (spherical-joint centre) in {M} [m].")
      .def_property_readonly(
          "characteristic_length", [](const RobossisModel& r) { return r.characteristic_length; },
          "L_c [m] of the homogeneous Jacobian.")
      .def_property_readonly(
          "length_limits", [](const RobossisModel& r) { return range_array(r, &Leg::length); },
          "numpy (3, 2): [lower, upper] of d_i [m] per leg.")
      .def_property_readonly(
          "active_limits", [](const RobossisModel& r) { return range_array(r, &Leg::active); },
          "numpy (3, 2): [lower, upper] of theta_i [rad] per leg.")
      .def_property_readonly(
          "passive_limits", [](const RobossisModel& r) { return range_array(r, &Leg::passive); },
          "numpy (3, 2): [lower, upper] of psi_i [rad] per leg.")
      .def_property_readonly(
          "cone_limits",
          [](const RobossisModel& r) {
            return to_numpy<3>(Vector3d(r.legs[0].cone_limit, r.legs[1].cone_limit, r.legs[2].cone_limit));
          },
          "Max spherical cone angle per leg [rad], numpy (3,).");
}

void bind_robossis_model_ik_fk(py::class_<RobossisModel>& c) {
  c.def(
       "ik",
       [](const RobossisModel& model, const py::object& position, const py::object& rotation) {
         return ik(model, vec3(position, "position"), rotation3(rotation, "rotation"));
       },
       "position"_a, "rotation"_a,
       "Closed-form IK (docs/robossis_kinematics.md section 4) for the moving-ring pose: position [m] (3,), "
       "rotation (3, 3). "
       "Returns IkResult (.ok, .lengths [m], .angles [rad], .passive_angles [rad], per-leg limit status).")
      .def(
          "fk",
          [](const RobossisModel& model, const py::object& lengths, const py::object& angles, const py::object& seed,
             const IntArg& iterations, double tolerance, bool check_limits) {
            const int max_iterations = int_value<int>(iterations, "max_iterations", 1, std::numeric_limits<int>::max());
            ROBOSSIS_THROW_UNLESS(std::isfinite(tolerance) && tolerance > 0,
                                  "tolerance = " << tolerance << " m^2; expected a finite value > 0");
            const Vector3d d = vec3(lengths, "lengths");
            ROBOSSIS_THROW_UNLESS((d.array() > 0.0).all(), "lengths = " << fmt(d) << " m; expected every d_i > 0");
            FkOptions opt;
            opt.max_iterations = max_iterations;
            opt.tolerance = tolerance;
            opt.check_limits = check_limits;
            return fk(model, d, vec3(angles, "angles"), seed.is_none() ? Vector3d::Zero() : vec3(seed, "seed"), opt);
          },
          "lengths"_a, "angles"_a, "seed"_a = py::none(), "max_iterations"_a = kFkMaxIterations,
          "tolerance"_a = kFkResidualTolerance, "check_limits"_a = true,
          "Numerical FK (docs/robossis_kinematics.md section 6): lengths d_i [m] (3,), active angles theta_i [rad] "
          "(3,) "
          "-> FkResult "
          "(.ok, .position, .rotation). seed = passive angles psi (3,) to warm start from (default zeros = home "
          "branch); tolerance on max |g_ij| [m^2].")
      .def(
          "ik_batch",
          [](const RobossisModel& model, const py::object& positions, const py::object& rotations, bool passive) {
            const auto P = as_array(positions, "positions", {-1, 3});
            const auto R = as_array(rotations, "rotations", {-1, 3, 3});
            const py::ssize_t n = rows(P);
            ROBOSSIS_THROW_UNLESS(rows(R) == n, "ik_batch: positions has N = " << n << " rows but rotations has N = "
                                                                               << rows(R) << "; expected the same N");
            py::array_t<bool> ok(n);
            py::array_t<double> lengths({n, py::ssize_t(3)}), angles({n, py::ssize_t(3)}), psi({n, py::ssize_t(3)});
            bool* o = ok.mutable_data();
            double* L = lengths.mutable_data();
            double* A = angles.mutable_data();
            double* Y = psi.mutable_data();
            const double* p = P.data();
            const double* r = R.data();
            py::ssize_t bad = -1;
            {
              py::gil_scoped_release release;
              IkResult res;
              for (py::ssize_t k = 0; k < n; ++k) {
                const Eigen::Map<const Vector3d> Pk(p + 3 * k);
                const Matrix3d Rk = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r + 9 * k);
                if (!is_rotation(Rk)) {
                  bad = k;
                  break;
                }
                ik(model, Pk, Rk, res);
                o[k] = res.ok();
                for (int i = 0; i < 3; ++i) {
                  L[3 * k + i] = res.lengths[i];
                  A[3 * k + i] = res.angles[i];
                  Y[3 * k + i] = res.passive_angles[i];
                }
              }
            }
            if (bad >= 0) {
              validate_rotation(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r + 9 * bad).eval(),
                                "rotations[" + std::to_string(bad) + "]");
            }
            if (passive) return py::make_tuple(ok, lengths, angles, psi);
            return py::make_tuple(ok, lengths, angles);
          },
          "positions"_a, "rotations"_a, "passive"_a = false,
          "IK over N poses in C++ with the GIL released: positions (N, 3) [m], rotations (N, 3, 3), float64 "
          "C-contiguous. Returns (ok (N,) bool, lengths (N, 3) [m], angles (N, 3) [rad]), plus passive angles "
          "(N, 3) when passive=True; row k equals model.ik(positions[k], rotations[k]).");
}

void bind_robossis_model_fk_batch_and_jacobians(py::class_<RobossisModel>& c) {
  c.def(
       "fk_batch",
       [](const RobossisModel& model, const py::object& lengths, const py::object& angles, bool warm_start) {
         const auto L = as_array(lengths, "lengths", {-1, 3});
         const auto A = as_array(angles, "angles", {-1, 3});
         const py::ssize_t n = rows(L);
         ROBOSSIS_THROW_UNLESS(rows(A) == n, "fk_batch: lengths has N = " << n << " rows but angles has N = " << rows(A)
                                                                          << "; expected the same N");
         py::array_t<bool> ok(n);
         py::array_t<double> pos({n, py::ssize_t(3)}), rot({n, py::ssize_t(3), py::ssize_t(3)});
         bool* o = ok.mutable_data();
         double* P = pos.mutable_data();
         double* R = rot.mutable_data();
         const double* l = L.data();
         const double* a = A.data();
         {
           py::gil_scoped_release release;
           FkResult res;
           Vector3d seed = Vector3d::Zero();
           for (py::ssize_t k = 0; k < n; ++k) {
             fk(model, Eigen::Map<const Vector3d>(l + 3 * k), Eigen::Map<const Vector3d>(a + 3 * k), seed, res);
             o[k] = res.ok();
             if (warm_start && res.ok()) seed = res.passive_angles;
             for (int i = 0; i < 3; ++i) {
               P[3 * k + i] = res.position[i];
               for (int j = 0; j < 3; ++j) R[9 * k + 3 * i + j] = res.rotation(i, j);
             }
           }
         }
         return py::make_tuple(ok, pos, rot);
       },
       "lengths"_a, "angles"_a, "warm_start"_a = false,
       "FK over N joint sets (GIL released): lengths (N, 3) [m], angles (N, 3) [rad]. Returns (ok (N,), "
       "positions (N, 3), rotations (N, 3, 3)). warm_start=True seeds each row from the previous solution "
       "(a trajectory); otherwise every row starts from zeros like model.fk(...).")
      .def(
          "jacobian",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation) {
            return Matrix6d(jacobian(model, vec3(position, "position"), rotation3(rotation, "rotation")));
          },
          "position"_a, "rotation"_a,
          "Velocity Jacobian J (6, 6) with q_dot = J t, q = (d1, th1, d2, th2, d3, th3), t = [v; w] of {M} in {F} "
          "(v of the ring centre [m/s], w [rad/s]). Rows of theta are not finite at a Type-I singularity.")
      .def(
          "passive_jacobian",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation) {
            const IkResult r = ik(model, vec3(position, "position"), rotation3(rotation, "rotation"));
            return Eigen::Matrix<double, 3, 6>(passive_jacobian(r));
          },
          "position"_a, "rotation"_a, "Passive-rate Jacobian J_psi (3, 6): psi_dot = J_psi t.")
      .def(
          "homogeneous_jacobian",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation) {
            const IkResult r = ik(model, vec3(position, "position"), rotation3(rotation, "rotation"));
            return Matrix6d(homogeneous_jacobian(model, r));
          },
          "position"_a, "rotation"_a,
          "Dimensionally homogeneous Jacobian J_h (6, 6), unitless (w columns / L_c, theta rows * d_i).")
      .def(
          "conditioning",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation, double min_sigma,
             double max_condition) {
            SingularityThresholds th;
            th.min_sigma = finite_scalar(min_sigma, "min_sigma", "");
            th.max_condition = finite_scalar(max_condition, "max_condition", "");
            return conditioning(model, vec3(position, "position"), rotation3(rotation, "rotation"), th);
          },
          "position"_a, "rotation"_a, "min_sigma"_a = kSingularMinSigma, "max_condition"_a = kSingularMaxCondition,
          "Conditioning of J_h at the pose (sigma_min, sigma_max, condition, singular flag).");
}

void bind_robossis_model_statics(py::class_<RobossisModel>& c) {
  c.def(
       "is_singular",
       [](const RobossisModel& model, const py::object& position, const py::object& rotation) {
         return is_singular(model, vec3(position, "position"), rotation3(rotation, "rotation"));
       },
       "position"_a, "rotation"_a, "Singularity flag at the pose (default thresholds).")
      .def(
          "wrench_from_efforts",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation,
             const py::object& efforts) {
            const Vector3d p = vec3(position, "position");
            const Matrix3d R = rotation3(rotation, "rotation");
            const Vector6d tau = vecn<6>(efforts, "efforts");
            const Matrix6d J = jacobian(model, p, R);
            ROBOSSIS_THROW_UNLESS(J.allFinite(), "wrench_from_efforts: the Jacobian at position "
                                                     << fmt(p)
                                                     << " m is not finite; expected a pose where the legs exist");
            const WrenchResult w = wrench_from_efforts_checked(J, tau);
            ROBOSSIS_THROW_UNLESS(w.ok,
                                  "wrench_from_efforts: efforts = "
                                      << fmt(tau)
                                      << " overflow the wrench J^T tau; expected efforts for which J^T tau is finite");
            return to_numpy<6>(w.wrench);
          },
          "position"_a, "rotation"_a, "efforts"_a,
          "Statics w = J^T tau: efforts (f1 [N], tau1 [N m], f2, tau2, f3, tau3) (6,) -> wrench [f; m] (6,) on the "
          "moving ring in {F}, moment about the ring centre. ValueError when the product overflows.")
      .def(
          "efforts_from_wrench",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation,
             const py::object& wrench_F) {
            const Matrix6d J = jacobian(model, vec3(position, "position"), rotation3(rotation, "rotation"));
            const Wrench w = py::isinstance<Wrench>(wrench_F) ? wrench_F.cast<Wrench>()
                                                              : Wrench::from_vector(vecn<6>(wrench_F, "wrench_F"));
            const EffortsResult r = efforts_from_wrench(J, w);
            return py::make_tuple(to_numpy<6>(r.efforts), r.ok);
          },
          "position"_a, "rotation"_a, "wrench_F"_a,
          "Actuator efforts (6,) that balance a wrench on the moving ring in {F}, moment about the ring centre (a "
          "Wrench or [f; m] (6,)): solves J^T tau = wrench_F. Returns (efforts, ok); ok is False at a singular J.")
      .def(
          "efforts_within_ratings",
          [](const RobossisModel& model, const py::object& efforts) {
            return efforts_within_ratings(model, vecn<6>(efforts, "efforts"));
          },
          "efforts"_a, "True when |f_i| <= max_force and |tau_i| <= max_torque for every leg.")
      .def(
          "reachable",
          [](const RobossisModel& model, const py::object& position, const py::object& rotation) {
            return reachable(model, Pose{vec3(position, "position"), rotation3(rotation, "rotation")});
          },
          "position"_a, "rotation"_a, "True when the pose is within every joint limit.")
      .def(
          "workspace_pose",
          [](const RobossisModel& model, const py::object& offset) {
            return workspace_pose(model, vecn<6>(offset, "offset"));
          },
          "offset"_a,
          "Pose displaced from home by offset (x, y, z [m], rx, ry, rz [rad]) (6,): P = P0 + offset[:3], R = "
          "exp(offset[3:]) R0.");
}

void bind_robossis_model_workspace(py::class_<RobossisModel>& c) {
  c.def(
       "workspace_report",
       [](const RobossisModel& model, const IntArg& samples, const IntArg& seed, double max_translation,
          double max_rotation, double translation_step, double rotation_step) {
         WorkspaceOptions opt;
         // At most 1e9: the sampling runs without the GIL and cannot be interrupted (about 1 us a sample).
         opt.samples = int_value<std::size_t>(samples, "samples", 1, 1000000000);
         opt.seed = int_value<std::uint64_t>(seed, "seed");
         opt.max_translation = max_translation;
         opt.max_rotation = max_rotation;
         opt.translation_step = translation_step;
         opt.rotation_step = rotation_step;
         opt.validate();  // before the GIL is released: a ValueError naming the field
         py::gil_scoped_release release;
         return workspace_report(model, opt);
       },
       "samples"_a = 20000, "seed"_a = 42, "max_translation"_a = 0.5, "max_rotation"_a = 3.141592653589793,
       "translation_step"_a = 0.002, "rotation_step"_a = 0.01,
       "Per-axis reachable ranges around home (marching + bisection) and the reachable fraction by seeded "
       "uniform sampling of the 6-D box with samples in [1, 1e9] (GIL released).")
      .def(
          "assembly_modes",
          [](const RobossisModel& model, const py::object& lengths, const py::object& angles,
             const py::object& reference, const IntArg& samples_arg) {
            const int samples = int_value<int>(samples_arg, "samples", 8, std::numeric_limits<int>::max());
            const Vector3d d = vec3(lengths, "lengths");
            ROBOSSIS_THROW_UNLESS((d.array() > 0.0).all(), "lengths = " << fmt(d) << " m; expected every d_i > 0");
            const Vector3d th = vec3(angles, "angles");
            Vector3d ref = Vector3d::Zero();
            const bool has_ref = !reference.is_none();
            if (has_ref) ref = vec3(reference, "reference");
            AssemblyModeOptions opt;
            opt.samples = samples;
            AssemblyModes r;
            {
              py::gil_scoped_release release;
              assembly_modes(model, d, th, r, has_ref ? &ref : nullptr, opt);
            }
            py::list modes;
            for (int k = 0; k < r.count; ++k) modes.append(r.modes[static_cast<std::size_t>(k)]);
            return py::make_tuple(modes, r.current);
          },
          "lengths"_a, "angles"_a, "reference"_a = py::none(), "samples"_a = 2048,
          "Every real assembly mode for the actuated joints (lengths [m] (3,), angles [rad] (3,)) from a cold "
          "start. Returns (modes: list[AssemblyMode], current: index of the mode nearest `reference` psi (3,), -1 "
          "without a reference).")
      .def("__repr__", [](const RobossisModel& r) {
        return "RobossisModel(name='" + r.name + "', home_position=" + fmt(r.home_position) + ")";
      });
}

void bind_robossis_model(py::module_& m) {
  py::class_<RobossisModel>
      c(m, "RobossisModel",
        "The Robossis 3-RRPS model (legs, limits, home pose, actuator ratings; the bones are "
        "in Scene). Load with load_robossis(). Frames: {F} fixed ring, {M} moving ring; all kinematics take the "
        "moving-ring pose X_FM as position [m] (3,) and rotation (3, 3).");
  bind_robossis_model_geometry(c);
  bind_robossis_model_ik_fk(c);
  bind_robossis_model_fk_batch_and_jacobians(c);
  bind_robossis_model_statics(c);
  bind_robossis_model_workspace(c);
}

void bind_robossis_loaders(py::module_& m) {
  m.def(
      "load_robossis",
      [](const py::object& path) {
        const std::string p = path_arg(path);
        set_last_path(p);
        RobossisModel model = load_robossis(p);
        set_last_path("");
        return model;
      },
      "path"_a = py::none(),
      "Load the Robossis robot (without its bones: load_robossis_scene) from a URDF file (None: the bundled "
      "urdf/robossis.urdf). FileNotFoundError when "
      "the file does not exist; ValueError naming the element for malformed content.");
  m.def(
      "load_robossis_from_string",
      [](const std::string& xml, const std::string& source) { return load_robossis_from_string(xml, source); }, "xml"_a,
      "source"_a = "<string>", "Load the Robossis model from URDF text; ValueError for malformed content.");
  m.def("default_robossis_urdf_path", &default_robossis_urdf_path, "Path of the bundled robossis.urdf.");
  m.def(
      "make_robossis_model",
      [](const std::string& layout) { return make_robossis_model<double>(leg_axis_layout_from_string(layout)); },
      "layout"_a = "radial",
      "The documented default model built in code; layout 'tangent' moves the actuated axes to the ring "
      "tangent (singular at home, docs/robossis_kinematics.md section 7).");
}

}  // namespace

void bind_robot(py::module_& m) {
  bind_kinematics_results(m);
  bind_workspace_results(m);
  bind_robossis_model(m);
  bind_robossis_loaders(m);
}

}  // namespace robossis::python
