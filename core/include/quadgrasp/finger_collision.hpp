#pragma once
// Stage 7: the paper's rectangular finger check (section III). Each finger is a rectangle of
// width W across the grasp axis and depth D along it, its inner face at the contact, slid out
// by the clearance the jaws open beyond the part while approaching. The region it sweeps is
// sampled on a half-pixel grid against every part pixel in view (the chosen part and the
// others); a small share of hits is tolerated for the quantised outline at the contact.
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/opposite_contact_search.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {

// Share of the sampled footprint of the finger at `contact`, on the side `outward` points to,
// that lands on part or obstacle pixels (off-frame samples count as occupied: unseen space is
// not known to be free).
float finger_overlap(const ImageView& part_mask, Point2f contact, Point2f outward,
                     const PlannerConfig& config);

bool fingers_collide(const ImageView& part_mask, const ContactPair& contacts,
                     const PlannerConfig& config);

}  // namespace quadgrasp
