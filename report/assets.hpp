// The scripts the pages carry, compiled in (cmake/Embed.cmake): "view3d.js", the 3-D view,
// and "three.min.js", the three.js bundle it draws with (report/vendor/three, MIT licence).
// Empty for an unknown name.
#pragma once

#include <string_view>

namespace hardpoint::report {

std::string_view asset(std::string_view name);

}  // namespace hardpoint::report
