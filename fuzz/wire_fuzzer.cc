// libFuzzer target: the wire check (procs/runtime/wire_schema.h) and the
// generated decoder of every femservo type.
//
// Input: one byte choosing the type, then the message body; the type's
// fingerprint is put in front, so the fuzzer explores bodies instead of
// guessing 8-byte hashes. Properties, checked with abort():
//  - CheckEncoded never crashes, whatever the bytes (also with the input as
//    is, against every type);
//  - what it accepts, the generated decoder decodes, using every byte;
//  - WalkEncoded (femservo dump) agrees with CheckEncoded.
// ASan/UBSan catch the rest (e.g. a decoder allocating what a length says).
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "femservo/bridge_cmd_t.hpp"
#include "femservo/control_status_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/fem_state_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "femservo/header_t.hpp"
#include "femservo/heartbeat_t.hpp"
#include "femservo/point_cloud_t.hpp"
#include "femservo/rgbd_frame_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "femservo/sim_clock_t.hpp"
#include "femservo/sim_push_t.hpp"
#include "femservo/sim_object_truth_t.hpp"
#include "femservo/task_t.hpp"
#include "procs/runtime/wire_schema.h"

namespace femservo {
namespace {

struct Decodable {
  const char* name;
  uint64_t fingerprint;
  int (*decode)(const uint8_t* data, int size);
};

template <class Msg>
Decodable Entry(const char* name) {
  return {name, static_cast<uint64_t>(Msg::getHash()), [](const uint8_t* data, int size) {
            Msg m;
            return m.decode(data, 0, size);
          }};
}

const std::vector<Decodable>& Types() {
  static const std::vector<Decodable> types = {
      Entry<bridge_cmd_t>("bridge_cmd_t"),           Entry<control_status_t>("control_status_t"),
      Entry<deformation_model_t>("deformation_model_t"), Entry<feature_points_t>("feature_points_t"),
      Entry<fem_state_t>("fem_state_t"),             Entry<gripper_cmd_t>("gripper_cmd_t"),
      Entry<header_t>("header_t"),                   Entry<heartbeat_t>("heartbeat_t"),
      Entry<point_cloud_t>("point_cloud_t"),         Entry<rgbd_frame_t>("rgbd_frame_t"),
      Entry<robot_state_t>("robot_state_t"),         Entry<sim_clock_t>("sim_clock_t"),
      Entry<sim_object_truth_t>("sim_object_truth_t"), Entry<task_t>("task_t"),
      Entry<sim_push_t>("sim_push_t"),
  };
  return types;
}

[[noreturn]] void Fail(const char* what, const char* type) {
  std::fprintf(stderr, "wire_fuzzer: %s (%s)\n", what, type);
  std::abort();
}

}  // namespace
}  // namespace femservo

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace femservo;
  if (size < 1 || size > (1u << 20)) return 0;
  const Decodable& t = Types()[data[0] % Types().size()];
  const wire::TypeSchema* schema = wire::FindType(t.name);
  if (schema == nullptr || schema->fingerprint != t.fingerprint) Fail("schema table and generated code disagree", t.name);

  std::vector<uint8_t> msg(8 + size - 1);
  for (int i = 0; i < 8; ++i) msg[i] = static_cast<uint8_t>(t.fingerprint >> (56 - 8 * i));
  std::copy(data + 1, data + size, msg.begin() + 8);
  for (bool finite : {true, false}) {
    if (!wire::CheckEncoded(*schema, msg.data(), msg.size(), finite)) {
      if (t.decode(msg.data(), static_cast<int>(msg.size())) != static_cast<int>(msg.size())) {
        Fail("CheckEncoded accepted what the decoder does not decode exactly", t.name);
      }
    }
  }
  const bool checked = !wire::CheckEncoded(*schema, msg.data(), msg.size(), false);
  const bool walked = !wire::WalkEncoded(*schema, msg.data(), msg.size(),
                                         [](const wire::WalkValue&, int64_t, int64_t) { return true; });
  if (checked != walked) Fail("WalkEncoded and CheckEncoded disagree", t.name);
  for (const wire::TypeSchema& any : wire::AllTypes()) (void)wire::CheckEncoded(any, data, size);
  return 0;
}
