#pragma once
// Stage 7: the paper's rectangular finger check (section III). Each finger is a rectangle of
// width W across the grasp axis and depth D along it, its inner face at the contact; the jaws
// open `clearance` beyond the part while approaching, so the region a finger sweeps reaches
// D + clearance out from the contact. Part pixels (the chosen part and every other part in
// view) whose centres lie in that region, grown by half a pixel all round so that partly
// covered pixels count, are collisions; a band at the contact is left out, where the quantised
// outline meets the finger's face. A few hits are tolerated (collision_tolerance of the area).
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/opposite_contact_search.hpp"
#include "quadgrasp/planner_config.hpp"

namespace quadgrasp {

// Part pixels in the swept region of the finger at `contact` on the side `outward` points to,
// the pad moved by `shift` along its face. Pixels off the frame count as hits: unseen space
// is not known to be free. Counting stops once it exceeds `stop_after`.
int finger_hits(const ImageView& part_mask, Point2f contact, Point2f outward, Point2f shift,
                const PlannerConfig& config, int stop_after);

// The hits a finger may have: collision_tolerance of its rectangle's area, rounded down.
int allowed_finger_hits(const PlannerConfig& config);

// Both pads shifted by `offset_px` along e = (-axis.y, axis.x) (the paper's off-centre
// grasp, section III; 0 = centred on the contact line).
bool fingers_collide(const ImageView& part_mask, const ContactPair& contacts,
                     const PlannerConfig& config, float offset_px = 0.0f);

// How far a pad may slide: the contact stays at least 1 px inside the pad's edge.
inline float max_finger_offset_px(const GripperModel& gripper) {
  return 0.5f * gripper.finger_width_px - 1.0f;
}

// When the centred pads collide and `slide` is set, slides both along the jaw in whole pixels,
// nearest first (0, 1, -1, 2, -2, ...), up to max_finger_offset_px. True with the first free
// offset.
bool free_finger_offset(const ImageView& part_mask, const ContactPair& contacts,
                        const PlannerConfig& config, bool slide, float& offset_px);

// Colliding candidates per level whose pads are slid: sliding costs up to W - 1 more checks,
// and a comb has thousands of colliding candidates, so this bounds the worst case. The
// cheapest candidates come first, so it is they that get the slides.
constexpr int kSlidCandidatesPerLevel = 64;

}  // namespace quadgrasp
