#pragma once
// The Cornell rectangle metric, from its definition: a grasp is right when a rectangle people
// labelled graspable lies within 30 degrees of its axis and overlaps the jaws' footprint by more
// than a quarter (IoU over pixel centres). Reads tests/data/images/cornell.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drawn_parts.hpp"
#include "planning_fixture.hpp"

namespace quadgrasp::test {

inline std::string cornell_path(const std::string& name) {
  return std::string(QUADGRASP_TEST_DATA) + "/images/cornell/" + name;
}

// The folder's gripper (tests/data/images/cornell/gripper.conf).
inline PlannerConfig cornell_config() {
  PlannerConfig config;
  config.gripper.max_opening_px = 70;
  config.gripper.finger_width_px = 23;
  config.gripper.finger_depth_px = 11.5f;
  return config;
}

using Rectangle = std::vector<Point2f>;  // four corners; corner 0 -> 1 runs along the closing

// The labelled rectangles of NAME_pos.txt: 'x1 y1 ... x4 y4' a line, corners rounded to whole
// pixels as the dataset's own evaluation does.
inline std::vector<Rectangle> labelled_rectangles(const std::string& name) {
  std::FILE* f = std::fopen(cornell_path(name + "_pos.txt").c_str(), "r");
  REQUIRE(f != nullptr);
  std::vector<Rectangle> rectangles;
  float v[8];
  while (std::fscanf(f, "%f %f %f %f %f %f %f %f", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                     &v[6], &v[7]) == 8) {
    Rectangle r;
    for (int k = 0; k < 4; ++k) r.push_back({std::round(v[2 * k]), std::round(v[2 * k + 1])});
    rectangles.push_back(r);
  }
  std::fclose(f);
  REQUIRE(!rectangles.empty());
  return rectangles;
}

// The jaws' footprint of a grasp as the rectangle metric draws it: centred on the contacts'
// midpoint, |p1p2| plus a finger depth each side along the axis, a finger width across it.
inline Rectangle footprint(const Grasp& g, const GripperModel& gripper) {
  const Point2f d = g.p2 - g.p1;
  const Point2f a = (1.0f / length(d)) * d;
  const Point2f n{-a.y, a.x};
  const Point2f half_along = (0.5f * length(d) + gripper.finger_depth_px) * a;
  const Point2f half_across = (0.5f * gripper.finger_width_px) * n;
  return {g.center - half_along - half_across, g.center + half_along - half_across,
          g.center + half_along + half_across, g.center - half_along + half_across};
}

inline float axis_deg(const Rectangle& r) {
  const float deg = std::atan2(r[1].y - r[0].y, r[1].x - r[0].x) * 57.29578f;
  return deg < 0 ? deg + 180.0f : deg;
}

// Intersection over union of the pixels whose centres the two rectangles cover.
inline float pixel_iou(const Rectangle& a, const Rectangle& b, int width, int height) {
  Canvas in_a(width, height), in_b(width, height);
  in_a.fill_polygon(a, 1);
  in_b.fill_polygon(b, 1);
  int both = 0, either = 0;
  for (std::size_t i = 0; i < in_a.pixels.size(); ++i) {
    both += in_a.pixels[i] & in_b.pixels[i];
    either += in_a.pixels[i] | in_b.pixels[i];
  }
  return either ? float(both) / float(either) : 0.0f;
}

// The Cornell rectangle metric: a person's rectangle within 30 degrees of the grasp's axis
// that overlaps its footprint by more than a quarter (IoU).
inline bool matches_a_person(const Grasp& g, const GripperModel& gripper, const std::string& name,
                      int width, int height) {
  const Rectangle planned = footprint(g, gripper);
  for (const Rectangle& label : labelled_rectangles(name)) {
    const float iou = pixel_iou(planned, label, width, height);
    UNSCOPED_INFO("label at axis " << axis_deg(label) << " deg: IoU " << iou);
    if (axis_gap_deg(axis_deg(planned), axis_deg(label)) <= 30.0f && iou > 0.25f) return true;
  }
  return false;
}

}  // namespace quadgrasp::test
