#include <sot/viewer/frame.hh>

#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace sot::viewer {

static_assert(std::endian::native == std::endian::little, "frames are sent in the machine's byte order");

namespace {

class Writer {
 public:
  explicit Writer(std::size_t count) { bytes_.reserve(count * sizeof(double)); }
  void put(double value) {
    char raw[sizeof(double)];
    std::memcpy(raw, &value, sizeof raw);
    bytes_.append(raw, sizeof raw);
  }
  template <typename Range> void putAll(const Range& values) {
    for (const double value : values) put(value);
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {
    if (bytes.size() % sizeof(double) != 0) throw std::invalid_argument("a frame is a whole number of doubles");
  }
  double get() {
    if (offset_ + sizeof(double) > bytes_.size()) throw std::invalid_argument("the frame ends too soon");
    double value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof value);
    offset_ += sizeof value;
    return value;
  }
  std::size_t count() {
    const double value = get();
    if (!(value >= 0 && value <= 1e6) || value != std::floor(value))
      throw std::invalid_argument("a count in the frame is not a count");
    return static_cast<std::size_t>(value);
  }
  bool atEnd() const { return offset_ == bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t offset_ = 0;
};

}  // namespace

std::string encodeFrame(const RobotFrame& frame) {
  std::size_t count = 11 + frame.joints.size() + frame.wrenches.size() + 1 + 10 * frame.persons.size();
  for (const SignalValue& signal : frame.signals) count += 1 + signal.value.size();
  Writer out(count);
  out.put(1);
  out.put(frame.time);
  out.put(frame.realTimeFactor);
  out.put(frame.sampledAt);
  out.putAll(frame.waist);
  out.put(static_cast<double>(frame.joints.size()));
  out.putAll(frame.joints);
  out.putAll(frame.wrenches);
  out.put(static_cast<double>(frame.persons.size()));
  for (const PersonView& person : frame.persons) {
    out.putAll(person.hand);
    out.putAll(person.held);
    out.putAll(person.force);
    out.put(person.holding ? 1 : 0);
  }
  for (const SignalValue& signal : frame.signals) {
    out.put(static_cast<double>(signal.value.size()));
    out.putAll(signal.value);
  }
  return out.take();
}

RobotFrame decodeFrame(std::string_view bytes, std::size_t jointCount, const std::vector<std::string>& signalNames) {
  Reader in(bytes);
  if (in.get() != 1) throw std::invalid_argument("not a robot frame (kind is not 1)");
  RobotFrame frame;
  frame.time = in.get();
  frame.realTimeFactor = in.get();
  frame.sampledAt = in.get();
  for (double& value : frame.waist) value = in.get();
  if (in.count() != jointCount) throw std::invalid_argument("the frame's joint count differs from the hello's");
  frame.joints.resize(jointCount);
  for (double& value : frame.joints) value = in.get();
  for (double& value : frame.wrenches) value = in.get();
  frame.persons.resize(in.count());
  for (PersonView& person : frame.persons) {
    for (double& value : person.hand) value = in.get();
    for (double& value : person.held) value = in.get();
    for (double& value : person.force) value = in.get();
    person.holding = in.get() != 0;
  }
  for (const std::string& name : signalNames) {
    SignalValue& signal = frame.signals.emplace_back();
    signal.name = name;
    signal.value.resize(in.count());
    for (double& value : signal.value) value = in.get();
  }
  if (!in.atEnd()) throw std::invalid_argument("the frame has values after its last signal");
  return frame;
}

std::array<double, 3> rollPitchYaw(const std::array<double, 9>& r) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): r20 = -sin(pitch), r21 = cos(pitch) sin(roll), r10 = sin(yaw) cos(pitch).
  return {std::atan2(r[7], r[8]), std::atan2(-r[6], std::hypot(r[7], r[8])), std::atan2(r[3], r[0])};
}

}  // namespace sot::viewer
