#include "varplan/plugin/path_shortener.h"

#include "varplan/plugin/path_utils.h"

namespace varplan {

PathShortener::~PathShortener() = default;

ShortenerResult PathShortener::shorten(const ShortenerRequest& request) {
  ShortenerResult result = doShorten(request);
  const Path& in = request.path;
  const char* refused = nullptr;
  if (result.path.size() < 2 || result.path.front() != in.front() || result.path.back() != in.back()) {
    refused = "it does not keep the exact start and goal";
  } else if (pathLength(result.path) > pathLength(in)) {
    refused = "it is longer";
  } else if (!request.checker.pathFree(result.path)) {
    refused = "it is not certified free";
  }
  if (refused != nullptr) {  // a shortener's fault never reaches the result
    result.message = std::string("the shortened path was refused (") + refused + "); the input is kept";
    result.path = in;
  }
  return result;
}

}  // namespace varplan
