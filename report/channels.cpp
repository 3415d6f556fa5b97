#include "report/channels.hpp"

#include <fmt/format.h>

namespace hardpoint::report {

std::string channel_label(const ChannelInfo& c) { return fmt::format("{} [{}]", c.name, c.unit); }

std::string column_label(const Column& c) { return fmt::format("{} [{}]", column_name(c), column_unit(c)); }

std::string input_label(Motion m) {
  const Column input{Column::Kind::Input, m};
  if (m == Motion::Steer) return fmt::format("steering wheel angle [{}]", column_unit(input));
  return fmt::format("{} [{}]", motion_name(m), column_unit(input));
}

}  // namespace hardpoint::report
