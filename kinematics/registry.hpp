#pragma once
// The channel registry: every output channel's name, unit, scope and one-line definition, in
// one table. The CSV header, `check`, study validation, the report's axis labels and
// docs/channels.md (checked by a test) all read it; no unit is guessed from a name.
#include <optional>
#include <span>
#include <string_view>

namespace hardpoint {

enum class Scope { Corner, Axle, Vehicle };

struct ChannelInfo {
  std::string_view name;        // base name; columns add _fl.._rr (corner) or _front/_rear (axle)
  std::string_view unit;        // mm, deg, %, - (a ratio), N/mm or N*m/deg
  Scope scope;
  std::string_view definition;  // one line; docs/channels.md gives the full definition
};

std::span<const ChannelInfo> channel_registry();
const ChannelInfo* find_channel(std::string_view name);  // by base name; nullptr if unknown

// The registry entry a result column belongs to ("camber_fl" -> camber), or nullopt for the
// input column, a position column or an unknown name.
const ChannelInfo* channel_of_column(std::string_view column);

// The unit of any result column: a channel's from the registry, mm for a position column
// (<POINT>_<corner>_x|y|z), the swept input's own (heave_mm, roll_deg, ...); empty if unknown.
std::string_view channel_unit(std::string_view column);

}  // namespace hardpoint
