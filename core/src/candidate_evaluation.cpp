#include "candidate_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "candidate_store.hpp"
#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/finger_collision.hpp"
#include "quadgrasp/floor_to_int.hpp"
#include "quadgrasp/grasp_cost.hpp"
#include "quadgrasp/opposite_contact_search.hpp"
#include "quadgrasp/orientation_spread.hpp"

namespace quadgrasp {
namespace {

// Alternatives closer than this to a chosen grasp, in both place and angle, are the same grasp
// sampled twice and are skipped.
constexpr float kDistinctAngleDeg = 15.0f;

Grasp to_grasp(const Candidate& c, int level, float finger_offset_px) {
  Grasp g;
  g.p1 = c.contacts.p1;
  g.p2 = c.contacts.p2;
  g.center = 0.5f * (c.contacts.p1 + c.contacts.p2);
  g.angle_deg = axis_angle_deg(c.contacts.axis);
  g.width_px = c.contacts.width;
  g.cost = c.cost;
  g.curvature = c.curvature;
  g.parallelism = c.parallelism;
  g.center_distance = c.center_distance;
  g.level = level;
  g.finger_offset_px = finger_offset_px;
  return g;
}

}  // namespace

CandidateEvaluation::CandidateEvaluation(const PlannerConfig& config, Workspace& workspace,
                                         PlanResult& result)
    : config_(config),
      workspace_(workspace),
      result_(result),
      cone_rad_(friction_cone_rad(config)),
      cone_limit_rad_(cone_rad_ - config.cone_margin_deg * static_cast<float>(kPi / 180.0)),
      opening_limit_px_(grasp_opening_limit_px(config.gripper)),
      curvature_radius_px_(curvature_radius_px(config.gripper.finger_width_px)) {
  workspace_.search.spreads.clear();
}

void CandidateEvaluation::evaluate(const BoundaryPixel& first_contact, LevelStats& stats) {
  ++stats.candidates;
  ++result_.candidates;
  Rejections& rejected = result_.rejected;
  ContactPair contacts;
  switch (find_opposite_contact(workspace_.boundary_image(), first_contact, opening_limit_px_,
                                contacts, &workspace_.interior_blocks)) {
    case ContactSearch::Found: break;
    case ContactSearch::NoNormal: ++rejected.no_normal; return;
    case ContactSearch::NoOpposite: ++rejected.no_opposite; return;
    case ContactSearch::TooWide: ++rejected.too_wide; return;
    case ContactSearch::LeavesPart: ++rejected.leaves_part; return;
  }
  float worst = worst_cone_angle(contacts);
  if (worst > cone_limit_rad_ && tilt_axis(contacts)) worst = worst_cone_angle(contacts);
  if (worst > cone_limit_rad_) {
    ++rejected.outside_cone;
    return;
  }
  Candidate c{contacts, 0, 0, worst / cone_rad_,
              center_distance_feature(contacts.p1, contacts.axis, result_.part)};
  if (!within_bound(c)) {
    ++rejected.over_bound;
    return;
  }
  ++stats.acceptable;
  if (!store_candidate(workspace_, c)) {
    dropped_candidates_ = true;
    result_.truncated = true;
  }
}

// The paper's curvature carries both contacts: the grasp is as steady as its less steady
// contact, so the larger of the two local spreads counts. The cost only grows with the
// curvature (the weights are not negative, and rounding keeps order), so a candidate over the
// bound without it, or with the first contact's spread alone, is rejected before the spread
// that could not save it is summed: most first contacts of a part without a grasp end here.
bool CandidateEvaluation::within_bound(Candidate& c) {
  const auto cost_with = [&](float curvature) {
    return weighted_cost({curvature, c.parallelism, c.center_distance}, config_.weights);
  };
  if (cost_with(0.0f) > config_.acceptance_bound) return false;
  const float first_spread = spread_at(c.contacts.p1);
  if (cost_with(first_spread / cone_rad_) > config_.acceptance_bound) return false;
  c.curvature = std::max(first_spread, spread_at(c.contacts.p2)) / cone_rad_;
  c.cost = cost_with(c.curvature);
  return c.cost <= config_.acceptance_bound;
}

float CandidateEvaluation::spread_at(Point2f contact) {
  // A contact lies within a pixel of the frame.
  const int cx = round_half_away_of_small(contact.x), cy = round_half_away_of_small(contact.y);
  float spread;
  if (workspace_.search.spreads.find(cx, cy, spread)) return spread;
  spread = local_orientation_spread(workspace_.boundary_image(), cx, cy, curvature_radius_px_);
  workspace_.search.spreads.store(cx, cy, spread);
  return spread;
}

float CandidateEvaluation::worst_cone_angle(const ContactPair& c) const {
  return larger_angle_between(c.axis, c.normal1, -1.0f * c.axis, c.normal2);
}

// Faces that are not parallel can still be grasped within both friction cones along the
// bisector of their normals: one more march, only for contacts that fail along the normal.
bool CandidateEvaluation::tilt_axis(ContactPair& contacts) const {
  const Point2f sum = contacts.normal1 - contacts.normal2;
  const float norm = length(sum);
  if (norm < 1.0e-3f) return false;
  const Point2f bisector = (1.0f / norm) * sum;
  if (angle_between(bisector, contacts.normal1) > cone_limit_rad_) return false;
  ContactPair tilted = contacts;
  if (march_to_opposite(workspace_.boundary_image(), contacts.p1, bisector, opening_limit_px_,
                        tilted, &workspace_.interior_blocks) != ContactSearch::Found)
    return false;
  contacts = tilted;
  return true;
}

bool CandidateEvaluation::distinct_from_chosen(const ContactPair& contacts, int chosen) const {
  if (chosen == 0) return true;  // nothing to be distinct from: no angle to take
  const Point2f centre = 0.5f * (contacts.p1 + contacts.p2);
  const float angle = axis_angle_deg(contacts.axis);
  for (int k = 0; k < chosen; ++k) {
    const Grasp& g = k == 0 ? result_.grasp : result_.alternatives[k - 1];
    float angle_gap = std::fabs(angle - g.angle_deg);
    if (angle_gap > 90.0f) angle_gap = 180.0f - angle_gap;
    if (length(centre - g.center) < 0.5f * config_.gripper.finger_width_px &&
        angle_gap < kDistinctAngleDeg)
      return false;
  }
  return true;
}

bool CandidateEvaluation::select(int level, float best_cost) {
  sort_candidates(workspace_);
  const std::uint32_t count = workspace_.candidate_count;
  workspace_.candidate_count = 0;
  const ImageView mask = workspace_.part_mask();
  int chosen = 0, slid_collisions = 0;
  for (std::uint32_t k = 0; k < count && chosen <= config_.alternatives; ++k) {
    const Candidate* c = &workspace_.search.candidates[workspace_.search.candidate_order[k]];
    // An earlier level did better. Not a break: the order is by 0.01 steps, then width, so a
    // cheaper candidate may still follow.
    if (chosen == 0 && c->cost >= best_cost) continue;
    if (!distinct_from_chosen(c->contacts, chosen)) continue;
    float offset = 0.0f;
    const bool slide = slid_collisions < kSlidCandidatesPerLevel;
    if ((slide && collides_at_every_offset(mask, c->contacts, config_)) ||
        !free_finger_offset(mask, c->contacts, config_, slide, offset)) {
      ++result_.rejected.collision;
      slid_collisions += slide;
      continue;
    }
    // The march steps half a pixel, so a hair-thin gap could hide between two steps.
    if (segment_inside_fraction(workspace_.boundary_image(), c->contacts.p1, c->contacts.p2) <
        kMinimumInsideShare) {
      ++result_.rejected.leaves_part;
      continue;
    }
    if (chosen == 0) {
      result_.grasp = to_grasp(*c, level, offset);
      result_.alternative_count = 0;
    } else {
      result_.alternatives[result_.alternative_count++] = to_grasp(*c, level, offset);
    }
    ++chosen;
  }
  return chosen > 0;
}

}  // namespace quadgrasp
