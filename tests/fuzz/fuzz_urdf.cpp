// Fuzz target: URDF loading from bytes. Any input must either load or throw robossis::InvalidArgument /
// robossis::FileError; never crash, hang, leak or trip a sanitizer. The first byte picks the loader.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "robossis/core/check.hpp"
#include "robossis/robot/load_robossis.hpp"
#include "robossis/sigma7/load_sigma7.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool sigma7 = data[0] & 1u;
  const std::string xml(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    if (sigma7) {
      const robossis::Sigma7Model m = robossis::load_sigma7_from_string(xml, "fuzz");
      (void)m;
    } else {
      const robossis::RobossisModel m = robossis::load_robossis_from_string(xml, "fuzz");
      (void)m;
    }
  } catch (const robossis::InvalidArgument&) {
  } catch (const robossis::FileError&) {
  }
  return 0;
}
