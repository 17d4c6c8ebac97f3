#pragma once
// `batch --overlay-dir DIR`: one overlay per image, DIR/<image name without .pgm>.ppm. The
// folder is made if it is missing (one level); two images that would write one overlay are
// refused before any work.
#include <string>
#include <vector>

namespace quadgrasp::cli {

// The value of --overlay-dir; throws CliError when it is empty.
std::string overlay_folder(const std::string& option, const std::string& value);

class OverlayNames {
 public:
  // No folder: no overlays. Throws CliError naming both images of a collision, or the folder
  // when it cannot be made or is not a folder.
  OverlayNames(const std::string& folder, const std::vector<std::string>& images);

  bool wanted() const { return !names_.empty(); }
  // The overlay of the i-th image.
  const std::string& name(std::size_t i) const { return names_.at(i); }

 private:
  std::vector<std::string> names_;
};

}  // namespace quadgrasp::cli
