// Fuzz target: the C API as a program. The input bytes are a sequence of operations (one opcode byte, then
// the operands it reads: slot indices, raw doubles with NaN, inf and huge values, NULL choices, flags) on a
// small table of handles: robots, Sigma.7 models, bone contacts, callback devices and haptic loops are
// created, used and freed in any order the contract allows. A freed handle is never passed again (that is
// undefined behaviour by the header's contract); a robot or device is freed only when no loop uses it; all
// handles are freed at the end, so LeakSanitizer sees any leak of a create/free pair. Checks after every call:
// the status is one of the documented codes, a failing status leaves a message, an ROBOSSIS_OK status never
// comes with a non-finite output, and no output is NaN ("outputs are never NaN").
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "robossis/c_api.h"
#include "fuzz_bytes.hpp"

namespace {

// Operand reader: past the end of the input everything reads as zero.
struct Bytes : robossis::fuzz::ByteReader {
  // A value from a byte: mostly plausible numbers, sometimes the IEEE specials and raw bits.
  double value() {
    const std::uint8_t k = byte();
    switch (k % 8) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return (k & 8 ? -1 : 1) * std::numeric_limits<double>::infinity();
      case 2: return raw();
      case 3: return (k & 8 ? -1 : 1) * 1e300;
      default: return (static_cast<double>(byte()) - 128.0) / (k & 16 ? 64.0 : 2048.0);
    }
  }
  void fill(double* v, int n) {
    for (int i = 0; i < n; ++i) v[i] = value();
  }
  // A rotation: identity, a quarter turn about z, or raw values (rarely a rotation).
  void rotation(double* r) {
    const std::uint8_t k = byte() % 4;
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, Rz[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    if (k == 3) fill(r, 9);
    else std::memcpy(r, k == 2 ? Rz : I, sizeof I);
  }
};

void check(int status) {
  if (status != ROBOSSIS_OK && status != ROBOSSIS_ERROR_NULL_ARGUMENT && status != ROBOSSIS_ERROR_INVALID_ARGUMENT &&
      status != ROBOSSIS_ERROR_FILE && status != ROBOSSIS_ERROR_UNREACHABLE && status != ROBOSSIS_ERROR_NOT_CONVERGED &&
      status != ROBOSSIS_ERROR_DEVICE)
    std::abort();  // ROBOSSIS_ERROR_INTERNAL is a bug by the header's own words
}

// Outputs: never NaN; finite when the call succeeded.
void check_out(int status, const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (std::isnan(v[i])) std::abort();
    if (status == ROBOSSIS_OK && !std::isfinite(v[i])) std::abort();
  }
}

// A frontend device whose samples come from the fuzz input: each read consumes a few bytes (pose, twist,
// time step, buttons, a result code), so the loop sees good, stale, non-finite and failing samples.
struct FuzzDevice {
  Bytes* in = nullptr;
  std::uint64_t sequence = 0;
  double time = 0.0;
  int fault = ROBOSSIS_FAULT_NONE;
};

int dev_read(void* user, robossis_device_reading* out) {
  auto& d = *static_cast<FuzzDevice*>(user);
  Bytes& in = *d.in;
  const std::uint8_t mode = in.byte();
  std::memset(out, 0, sizeof *out);
  if (mode % 16 != 1) ++d.sequence;  // 1 in 16: a repeated (stale) sample
  d.time += mode & 32 ? in.value() : 1e-3;
  out->sequence = d.sequence;
  out->time = d.time;
  if (mode & 64) in.fill(out->position, 3);
  in.rotation(out->rotation);
  if (mode & 128) in.fill(out->twist, 6);
  out->buttons = in.byte() % 4;
  if (mode % 16 == 2) {
    d.fault = ROBOSSIS_FAULT_SDK_ERROR;
    return ROBOSSIS_DEVICE_RESULT_FAULT;
  }
  return ROBOSSIS_DEVICE_RESULT_OK;
}
int dev_write(void*, const robossis_device_command* c) {
  for (double f : c->force_D)
    if (!std::isfinite(f)) std::abort();  // the HapticDevice layer rejects non-finite commands before us
  for (double m : c->torque_D)
    if (!std::isfinite(m)) std::abort();
  return ROBOSSIS_DEVICE_RESULT_OK;
}
int dev_fault(void* user) { return static_cast<FuzzDevice*>(user)->fault; }

constexpr int kSlots = 3;

struct Table {
  std::array<robossis_robot*, kSlots> robot{};
  std::array<robossis_sigma7*, kSlots> sigma7{};
  std::array<robossis_bone_contact*, kSlots> bones{};
  std::array<robossis_device*, kSlots> device{};
  std::array<FuzzDevice, kSlots> device_state{};
  std::array<robossis_haptic_loop*, kSlots> loop{};
  std::array<int, kSlots> loop_robot{}, loop_device{};  // which slots a loop uses

  bool robot_in_use(int i) const {
    for (int k = 0; k < kSlots; ++k)
      if (loop[k] != nullptr && loop_robot[k] == i) return true;
    return false;
  }
  bool device_in_use(int i) const {
    for (int k = 0; k < kSlots; ++k)
      if (loop[k] != nullptr && loop_device[k] == i) return true;
    return false;
  }
  ~Table() {
    for (auto* l : loop) robossis_haptic_loop_free(l);
    for (auto* b : bones) robossis_bone_contact_free(b);
    for (auto* d : device) robossis_device_free(d);
    for (auto* r : robot) robossis_robot_free(r);
    for (auto* s : sigma7) robossis_sigma7_free(s);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{{data, size}};
  Table t;
  int ops = 0;
  while (!in.done() && ops++ < 256) {
    const std::uint8_t op = in.byte();
    const int i = in.byte() % kSlots;
    int s = ROBOSSIS_OK;
    switch (op % 20) {
      case 0:  // robot load (NULL = the bundled URDF; a missing file is a FILE error)
        if (t.robot[i] == nullptr) {
          s = robossis_robot_load(op & 32 ? "/nonexistent/robossis.urdf" : nullptr, &t.robot[i]);
          if ((s == ROBOSSIS_OK) != (t.robot[i] != nullptr)) std::abort();
        }
        break;
      case 1:
        if (!t.robot_in_use(i)) {
          robossis_robot_free(t.robot[i]);
          t.robot[i] = nullptr;
        }
        break;
      case 2: {
        double p[3], r[9];
        s = robossis_robot_home(op & 32 ? nullptr : t.robot[i], p, r);
        if (s == ROBOSSIS_OK) {
          check_out(s, p, 3);
          check_out(s, r, 9);
        }
        break;
      }
      case 3: {
        double p[3], r[9];
        in.fill(p, 3);
        in.rotation(r);
        robossis_ik_result out;
        s = robossis_robot_ik(t.robot[i], p, r, &out);
        if (s == ROBOSSIS_OK || s == ROBOSSIS_ERROR_UNREACHABLE) {
          check_out(s, out.lengths, 3);
          check_out(s, out.angles, 3);
          check_out(s, out.passive_angles, 3);
          if (s == ROBOSSIS_OK && (out.status != 0 || out.failed_leg != -1)) std::abort();
        }
        break;
      }
      case 4: {
        double d[3], a[3], seed[3];
        in.fill(d, 3);
        in.fill(a, 3);
        in.fill(seed, 3);
        robossis_fk_result out;
        s = robossis_robot_fk(t.robot[i], d, a, op & 32 ? nullptr : seed, &out);
        if (s == ROBOSSIS_OK || s == ROBOSSIS_ERROR_NOT_CONVERGED) {
          check_out(s, out.position, 3);
          check_out(s, out.rotation, 9);
          check_out(s, out.passive_angles, 3);
          check_out(s, &out.residual, 1);
        }
        break;
      }
      case 5:  // Sigma.7 model load / free
        if (t.sigma7[i] == nullptr) {
          s = robossis_sigma7_load(nullptr, &t.sigma7[i]);
        } else {
          robossis_sigma7_free(t.sigma7[i]);
          t.sigma7[i] = nullptr;
        }
        break;
      case 6: {
        double q[7], p[3], r[9], gap = 0.0;
        in.fill(q, 7);
        s = robossis_sigma7_forward(t.sigma7[i], q, p, r, op & 32 ? nullptr : &gap);
        if (s == ROBOSSIS_OK || s == ROBOSSIS_ERROR_NOT_CONVERGED) {
          check_out(s, p, 3);
          check_out(s, r, 9);
          check_out(s, &gap, 1);
        }
        break;
      }
      case 7: {
        double p[3], r[9], q[7];
        in.fill(p, 3);
        in.rotation(r);
        s = robossis_sigma7_inverse(t.sigma7[i], p, r, in.value(), q);
        if (s == ROBOSSIS_OK || s == ROBOSSIS_ERROR_UNREACHABLE) check_out(s, q, 7);
        break;
      }
      case 8: {  // SAT contact from raw boxes
        robossis_obb a, b;
        in.fill(a.center, 3);
        in.rotation(a.rotation);
        in.fill(a.half_extents, 3);
        in.fill(b.center, 3);
        in.rotation(b.rotation);
        in.fill(b.half_extents, 3);
        robossis_contact c;
        s = robossis_obb_contact(&a, op & 32 ? nullptr : &b, &c);
        if (s == ROBOSSIS_OK) {
          check_out(s, &c.depth, 1);
          check_out(s, c.normal, 3);
          check_out(s, c.point, 3);
          check_out(s, &c.separation, 1);
          if (c.depth < 0 || c.axis < 0 || c.axis > 14) std::abort();
        }
        break;
      }
      case 9:  // bone contact create (robot NULL = the default femur; params raw or NULL) / free
        if (t.bones[i] == nullptr) {
          robossis_penalty_parameters p;
          in.fill(&p.stiffness, 1);
          in.fill(&p.damping, 1);
          in.fill(&p.angular_damping, 1);
          s = robossis_bone_contact_create(op & 32 ? t.robot[i] : nullptr, op & 64 ? nullptr : &p, &t.bones[i]);
          if ((s == ROBOSSIS_OK) != (t.bones[i] != nullptr)) std::abort();
        } else {
          robossis_bone_contact_free(t.bones[i]);
          t.bones[i] = nullptr;
        }
        break;
      case 10: {
        double p[3], r[9], v[6], w[6];
        int contacts = -1;
        double depth = 0.0;
        in.fill(p, 3);
        in.rotation(r);
        in.fill(v, 6);
        s = robossis_bone_contact_compute(t.bones[i], p, r, op & 32 ? nullptr : v, w, &contacts, &depth);
        if (s == ROBOSSIS_OK || s == ROBOSSIS_ERROR_INVALID_ARGUMENT) {
          check_out(s, w, 6);
          check_out(s, &depth, 1);
          if (s == ROBOSSIS_OK && (contacts < 0 || depth < 0)) std::abort();
        }
        break;
      }
      case 11: {
        int proximal = -1, distal = -1;
        s = robossis_bone_contact_box_counts(t.bones[i], &proximal, &distal);
        robossis_obb box;
        const int index = static_cast<int>(static_cast<std::int8_t>(in.byte()));
        const int sd = robossis_bone_contact_box(t.bones[i], in.byte() % 3, index, &box);
        check(sd);
        if (sd == ROBOSSIS_OK) {
          check_out(sd, box.center, 3);
          check_out(sd, box.rotation, 9);
          check_out(sd, box.half_extents, 3);
        }
        break;
      }
      case 12:  // callback device create / free
        if (t.device[i] == nullptr) {
          t.device_state[i] = FuzzDevice{&in};
          robossis_device_callbacks cb{};
          cb.user = &t.device_state[i];
          cb.read = op & 32 ? nullptr : dev_read;  // a missing required callback is refused
          cb.write = dev_write;
          cb.fault_reason = dev_fault;
          robossis_device_capabilities caps = robossis_device_capabilities_default();
          if (op & 64) in.fill(&caps.max_force, 4);
          s = robossis_device_from_callbacks(&cb, op & 128 ? nullptr : &caps, &t.device[i]);
          if ((s == ROBOSSIS_OK) != (t.device[i] != nullptr)) std::abort();
        } else if (!t.device_in_use(i)) {
          robossis_device_free(t.device[i]);
          t.device[i] = nullptr;
        }
        break;
      case 13: {  // device calls through the HapticDevice interface
        robossis_device_reading r;
        robossis_device_command c{};
        switch (in.byte() % 5) {
          case 0: s = robossis_device_open(t.device[i]); break;
          case 1: s = robossis_device_enable_forces(t.device[i], in.byte() & 1); break;
          case 2:
            s = robossis_device_read(t.device[i], &r);
            if (s == ROBOSSIS_OK) {
              check_out(s, r.position, 3);
              check_out(s, r.rotation, 9);
              check_out(s, r.twist, 6);
            }
            break;
          case 3:
            in.fill(c.force_D, 3);
            in.fill(c.torque_D, 3);
            in.fill(&c.gripper_force, 1);
            in.fill(&c.expiry, 1);
            s = robossis_device_write(t.device[i], &c);
            break;
          default: robossis_device_close(t.device[i]);
        }
        const int state = robossis_device_state(t.device[i]), reason = robossis_device_fault_reason(t.device[i]);
        if (state < ROBOSSIS_DEVICE_CLOSED || state > ROBOSSIS_DEVICE_FAULT || reason < 0 ||
            reason > ROBOSSIS_FAULT_OTHER)
          std::abort();
        break;
      }
      case 14:  // haptic loop create (raw config or defaults) / free
        if (t.loop[i] == nullptr) {
          const int r = in.byte() % kSlots, d = in.byte() % kSlots;
          robossis_haptic_loop_config c = robossis_haptic_loop_config_default();
          if (op & 32) in.fill(&c.max_linear_velocity, 3);
          if (op & 64) in.fill(&c.stiffness, 5);
          c.ideal_drives = in.byte() & 1;
          c.clutch_button = static_cast<int>(static_cast<std::int8_t>(in.byte())) % 40;
          s = robossis_haptic_loop_create(t.robot[r], t.device[d], op & 128 ? nullptr : &c, &t.loop[i]);
          if ((s == ROBOSSIS_OK) != (t.loop[i] != nullptr)) std::abort();
          t.loop_robot[i] = r;
          t.loop_device[i] = d;
        } else {
          robossis_haptic_loop_free(t.loop[i]);
          t.loop[i] = nullptr;
        }
        break;
      case 15: s = robossis_haptic_loop_start(t.loop[i]); break;
      case 16: s = robossis_haptic_loop_reenable(t.loop[i]); break;
      default: {  // ticks: the most common operation
        const double dt = op & 32 ? in.value() : 1e-3;
        const int n = 1 + in.byte() % 16;
        for (int k = 0; k < n && s == ROBOSSIS_OK; ++k) {
          robossis_haptic_snapshot snap;
          s = robossis_haptic_loop_tick(t.loop[i], dt, op & 64 ? nullptr : &snap);
          check(s);
          if (!(op & 64) && t.loop[i] != nullptr) {
            check_out(s, snap.X_FM_command_position, 3);
            check_out(s, snap.X_FM_command_rotation, 9);
            check_out(s, snap.X_FM_position, 3);
            check_out(s, snap.X_FM_rotation, 9);
            check_out(s, snap.q, 6);
            check_out(s, snap.wrench_F, 6);
            check_out(s, snap.command_force_D, 3);
            check_out(s, snap.command_torque_D, 3);
            check_out(s, &snap.max_depth, 1);
            if ((s == ROBOSSIS_OK) != (snap.status == 0)) std::abort();
          }
        }
        break;
      }
    }
    check(s);
    if (s != ROBOSSIS_OK && op % 20 < 15 && robossis_last_error_message()[0] == '\0') std::abort();
  }
  return 0;
}
