#include "varplan/plugin/geometry.h"

namespace varplan {
namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

bool isPlanar(const Shape& shape) {
  return std::holds_alternative<Rectangle>(shape) || std::holds_alternative<Polygon>(shape);
}

std::string shapeKindName(const Shape& shape) {
  return std::visit(
      Overloaded{[](const Rectangle&) { return "rectangle"; }, [](const Polygon&) { return "polygon"; },
                 [](const Box&) { return "box"; }, [](const Sphere&) { return "sphere"; },
                 [](const Cylinder&) { return "cylinder"; }, [](const Capsule&) { return "capsule"; },
                 [](const Mesh&) { return "mesh"; }},
      shape);
}

}  // namespace varplan
