#pragma once
// Every number a URDF gives its geometry and joints, checked before urdfdom reads them: urdfdom
// throws away a collision element whose numbers it cannot parse (the link then has no geometry,
// silently) and accepts "nan". So: finite numbers, the right count, positive sizes.
#include "xml_document.h"

namespace varplan::urdf {

/** \brief Throws InputError naming the element's line for an <origin> (xyz, rpy), a joint
 *  <axis>, or a <collision> geometry (box size, sphere radius, cylinder radius and length,
 *  mesh scale) that is not made of finite numbers of the right count and sign. */
void validateNumbers(const xml::XmlDocument& doc);

}  // namespace varplan::urdf
