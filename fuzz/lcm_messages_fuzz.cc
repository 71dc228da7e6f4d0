// The decode paths of every nhms LCM type on arbitrary bytes, as a message arriving on a project
// channel meets them: lcm-gen's decode of each type, IdentifyMessageType (by fingerprint), the
// typed Subscription's decode check behind a real LCM transport (memq://), and the monitors'
// DecodeMessageFields. None may crash, and they must agree: at most one type decodes the bytes
// exactly, the fingerprint names it, the subscription of that type takes it and every other one
// counts it as undecodable, and the monitor shows fields exactly then.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "nhms/monitor/message_fields.h"
#include "nhms/transport/lcm_transport.h"
#include "nhms/transport/messages.h"
#include "nhms/transport/subscription.h"

#include "fuzz_check.h"

namespace {

constexpr char kChannel[] = "NHMS_FUZZ";

// One type's view of the bytes: its own decode, and its subscription on kChannel.
class TypeCheck {
 public:
  virtual ~TypeCheck() = default;
  virtual std::string_view name() const = 0;
  virtual bool DecodesExactly(const std::uint8_t* data, int size) const = 0;
  virtual std::int64_t received() const = 0;
  virtual std::int64_t undecodable() const = 0;
};

template <class Msg>
class TypeCheckOf final : public TypeCheck {
 public:
  TypeCheckOf(nhms::LcmTransport& transport, std::string_view name)
      : name_(name), subscription_(transport, kChannel) {}

  std::string_view name() const override { return name_; }

  bool DecodesExactly(const std::uint8_t* data, int size) const override {
    Msg message{};
    int decoded = -1;
    try {
      decoded = message.decode(data, 0, size);
    } catch (const std::exception&) {
      return false;  // lcm-gen's decode throws on some corrupt string lengths
    }
    if (decoded != size) return false;
    // What decoded encodes again, to bytes that decode again to the same encoding.
    std::vector<std::uint8_t> first(static_cast<std::size_t>(message.getEncodedSize()));
    const int first_size = message.encode(first.data(), 0, static_cast<int>(first.size()));
    NHMS_FUZZ_CHECK(first_size > 0, std::string(name_) + ": re-encoding failed");
    Msg again{};
    NHMS_FUZZ_CHECK(again.decode(first.data(), 0, first_size) == first_size,
                    std::string(name_) + ": its own encoding does not decode");
    std::vector<std::uint8_t> second(static_cast<std::size_t>(again.getEncodedSize()));
    const int second_size = again.encode(second.data(), 0, static_cast<int>(second.size()));
    NHMS_FUZZ_CHECK(second_size == first_size &&
                        std::equal(first.begin(), first.begin() + first_size, second.begin()),
                    std::string(name_) + ": encoding not stable");
    return true;
  }

  std::int64_t received() const override { return subscription_.received_count(); }
  std::int64_t undecodable() const override { return subscription_.undecodable_count(); }

 private:
  std::string_view name_;
  nhms::Subscription<Msg> subscription_;
};

struct Harness {
  nhms::LcmTransport transport{"memq://"};
  std::vector<std::unique_ptr<TypeCheck>> types;

  Harness() {
    transport.SetDropFilter({});
    nhms::ForEachMessageType(*this);
  }
  template <class Msg>
  void Visit(std::string_view name) {
    types.push_back(std::make_unique<TypeCheckOf<Msg>>(transport, name));
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 20)) return -1;  // an LCM message is at most a few hundred bytes here
  static Harness harness;
  const int n = static_cast<int>(size);

  const std::string_view identified = nhms::IdentifyMessageType(data, n);
  const TypeCheck* decoded_as = nullptr;
  std::vector<std::int64_t> received_before, undecodable_before;
  for (const auto& type : harness.types) {
    received_before.push_back(type->received());
    undecodable_before.push_back(type->undecodable());
    if (!type->DecodesExactly(data, n)) continue;
    NHMS_FUZZ_CHECK(decoded_as == nullptr, "decodes as two types");
    decoded_as = type.get();
  }
  if (decoded_as != nullptr) {
    NHMS_FUZZ_CHECK(identified == decoded_as->name(), std::string(identified));
  }

  harness.transport.PublishBytes(kChannel, data, n);
  NHMS_FUZZ_CHECK(harness.transport.Drain() == 1, "memq:// lost the message");
  for (std::size_t i = 0; i < harness.types.size(); ++i) {
    const TypeCheck& type = *harness.types[i];
    const bool took = type.received() - received_before[i] == 1;
    const bool refused = type.undecodable() - undecodable_before[i] == 1;
    NHMS_FUZZ_CHECK(took != refused, std::string(type.name()) + ": counted neither or both");
    NHMS_FUZZ_CHECK(took == (&type == decoded_as), std::string(type.name()) + ": disagrees");
  }

  const auto fields = nhms::DecodeMessageFields(data, n);
  NHMS_FUZZ_CHECK(fields.has_value() == (decoded_as != nullptr), "monitor disagrees");
  return 0;
}
