// The explorer page. Everything is inline (no server, network or fonts); the
// script draws with SVG from the JSON in <script id="data">. The page itself
// is src/explore/page.html, compiled in by CMake (cmake/embed.cmake).
#include "explore/page_template.hpp"

#include <string_view>

namespace alphadecomp::detail {

std::string_view explore_page_html();

const std::string& explore_template() {
  static const std::string page(explore_page_html());
  return page;
}

}  // namespace alphadecomp::detail
