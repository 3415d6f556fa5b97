// The studio's page and its own script and style, compiled in (cmake/Embed.cmake):
// "studio.html", "studio.js", "studio.css". The 3-D view and three.js are report's
// (report/assets.hpp). Empty for an unknown name.
#pragma once

#include <string_view>

namespace hardpoint::studio {

std::string_view asset(std::string_view name);

}  // namespace hardpoint::studio
