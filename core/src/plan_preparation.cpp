#include "plan_preparation.hpp"

#include "quadgrasp/boundary_image.hpp"
#include "quadgrasp/interior_blocks.hpp"
#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {
namespace {

Status check_inputs(const ImageView& image, const PlannerConfig& config) {
  if (validate(config) != Status::Ok) return Status::InvalidConfig;
  if (image.data == nullptr || image.width <= 0 || image.height <= 0 ||
      image.stride < image.width)
    return Status::InvalidImage;
  if (image.width > kMaxWidth || image.height > kMaxHeight) return Status::FrameTooLarge;
  return Status::Ok;
}

}  // namespace

Status prepare_part(const ImageView& image, const PlannerConfig& config, Workspace& workspace,
                    PlanResult& result, PlanObserver* observer) {
  result = PlanResult{};
  result.status = check_inputs(image, config);
  if (result.status != Status::Ok) return result.status;
  workspace.width = image.width;
  workspace.height = image.height;
  workspace.windows.count = 0;
  workspace.boundary.count = 0;
  result.status = segment(image, config.segmentation, workspace.segmentation,
                          workspace.part_mask_for_writing(), result.part);
  if (observer) observer->phase_done(PlanPhase::Segmentation, 0);
  const bool boundary_fits =
      encode_boundary(workspace.part_mask(), result.part, workspace.part_bits,
                      workspace.boundary_image_for_writing(), workspace.boundary);
  if (!boundary_fits && result.status == Status::Ok) result.status = Status::BoundaryFull;
  clear_interior_blocks(image.height, workspace.interior_blocks);
  result.part.boundary_px = workspace.boundary.count;
  if (observer) observer->phase_done(PlanPhase::BoundaryImage, 0);
  return result.status;
}

}  // namespace quadgrasp
