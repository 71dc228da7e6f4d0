// Each nhms LCM type's one list of fields (src/nhms/core/*_fields.h) names every field of its
// lcm_types/*.lcm exactly once, in the .lcm's order (the mac, the encoding's signature, aside),
// and every .lcm has such a list: a field added to the .lcm and forgotten in its list fails here.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nhms/core/command_fields.h"
#include "nhms/core/controller_state_fields.h"
#include "nhms/core/plant_state_fields.h"
#include "nhms/core/reference_fields.h"
#include "nhms/core/sensor_fields.h"
#include "nhms/core/setpoint_answer_fields.h"
#include "nhms/core/setpoint_fields.h"
#include "nhms/core/sim_status_fields.h"
#include "nhms/transport/messages.h"

#include "support/lcm_fields.h"

namespace nhms {
namespace {

// The names the .lcm gives `type`'s fields, in order.
std::vector<std::string> LcmFieldNames(const std::string& type) {
  std::vector<std::string> names;
  for (const test::LcmField& field : test::LcmFields(type)) names.push_back(field.name);
  return names;
}

// The names a list visits on one default message, in order.
template <class Message, class ForEach>
std::vector<std::string> Listed(ForEach for_each) {
  Message message{};
  std::vector<std::string> names;
  for_each([&names](const char* name, const auto& /*value*/) { names.emplace_back(name); },
           message);
  return names;
}

// Each LCM type and the names its list gives.
std::map<std::string, std::vector<std::string>> Lists() {
  return {
      {"sensor_t", Listed<sensor_t>([](auto&& v, auto& m) { ForEachSensorMessageField(v, m); })},
      {"command_t", Listed<command_t>([](auto&& v, auto& m) { ForEachCommandMessageField(v, m); })},
      {"controller_state_t", Listed<controller_state_t>([](auto&& v, auto& m) {
         ForEachControllerStateMessageField(v, m);
       })},
      {"plant_state_t",
       Listed<plant_state_t>([](auto&& v, auto& m) { ForEachPlantStateMessageField(v, m); })},
      {"reference_t",
       Listed<reference_t>([](auto&& v, auto& m) { ForEachReferenceMessageField(v, m); })},
      {"sim_status_t",
       Listed<sim_status_t>([](auto&& v, auto& m) { ForEachSimStatusMessageField(v, m); })},
      {"setpoint_t",
       Listed<setpoint_t>([](auto&& v, auto& m) { ForEachSetpointMessageField(v, m); })},
      {"setpoint_answer_t", Listed<setpoint_answer_t>([](auto&& v, auto& m) {
         ForEachSetpointAnswerMessageField(v, m);
       })},
  };
}

TEST(MessageFieldListsTest, EachListNamesEveryFieldOfItsLcmFileOnceInOrder) {
  for (const auto& [type, listed] : Lists()) {
    EXPECT_EQ(listed, LcmFieldNames(type))
        << type << ": its list and lcm_types/" << type << ".lcm differ";
  }
}

TEST(MessageFieldListsTest, EveryLcmTypeHasAList) {
  std::vector<std::string> listed;
  for (const auto& [type, names] : Lists()) listed.push_back(type);
  EXPECT_EQ(listed, test::LcmTypes());
}

}  // namespace
}  // namespace nhms
