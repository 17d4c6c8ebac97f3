// Planning allocates nothing: every allocation function of the process is replaced here and
// counted while a plan runs.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "planning_fixture.hpp"
#include "quadgrasp/scene_plan.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void __libc_free(void*);

namespace {
bool counting = false;
int allocations = 0;
void note() { allocations += counting; }
}  // namespace

extern "C" void* malloc(std::size_t n) { note(); return __libc_malloc(n); }
extern "C" void* calloc(std::size_t a, std::size_t b) { note(); return __libc_calloc(a, b); }
extern "C" void* realloc(void* p, std::size_t n) { note(); return __libc_realloc(p, n); }
extern "C" void free(void* p) { __libc_free(p); }
void* operator new(std::size_t n) { note(); return __libc_malloc(n ? n : 1); }
void* operator new[](std::size_t n) { note(); return __libc_malloc(n ? n : 1); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

using namespace quadgrasp;
using namespace quadgrasp::test;

TEST_CASE("the allocation counter sees allocations") {
  counting = true;
  allocations = 0;
  void* p = std::malloc(16);
  int* q = new int(3);
  counting = false;
  std::free(p);
  delete q;
  CHECK(allocations == 2);
}

TEST_CASE("planning, found or not, and the exhaustive reference allocate nothing") {
  Canvas part(200, 160);
  part.fill_rectangle(100, 80, 90, 40, 25);
  part.fill_circle(40, 40, 12);
  Canvas too_wide(300, 300);
  too_wide.fill_circle(150, 150, 120);
  static PlanResult result;
  Workspace& ws = shared_workspace();
  counting = true;
  allocations = 0;
  const Status a = plan(part.view(), PlannerConfig{}, ws, result);
  const Status b = plan(too_wide.view(), PlannerConfig{}, ws, result);
  const Status c = plan_exhaustive(part.view(), PlannerConfig{}, ws, result);
  counting = false;
  CHECK(a == Status::Ok);
  CHECK(b == Status::NoGrasp);
  CHECK(c == Status::Ok);
  CHECK(allocations == 0);
}

TEST_CASE("every part, the hand-over to the next part and the median clean-up allocate nothing") {
  Canvas scene(320, 200);
  scene.fill_rectangle(100, 100, 180, 180, 0);  // no grasp: the next part is tried
  scene.fill_rectangle(260, 100, 40, 30, 0);
  static ScenePlan parts;
  static PlanResult result;
  PlannerConfig cleaned;
  cleaned.segmentation.cleanup = NoiseCleanup::Always;
  cleaned.segmentation.part.choice = PartChoice::Nearest;
  cleaned.segmentation.part.point_x = 300;
  Workspace& ws = shared_workspace();
  counting = true;
  allocations = 0;
  const Status a = plan(scene.view(), PlannerConfig{}, ws, result);
  const int rank = result.part.rank;
  const Status b = plan_every_part(scene.view(), PlannerConfig{}, ws, parts, result);
  const Status c = plan(scene.view(), cleaned, ws, result);
  counting = false;
  CHECK(a == Status::Ok);
  CHECK(rank == 1);
  CHECK(b == Status::Ok);
  CHECK(parts.count == 2);
  CHECK(c == Status::Ok);
  CHECK(allocations == 0);
}
