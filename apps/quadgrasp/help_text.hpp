#pragma once
// The words --help prints, one text per command.
namespace quadgrasp::cli {

extern const char* const kMainHelp;
extern const char* const kPlanHelp;
extern const char* const kBatchHelp;
extern const char* const kPickHelp;
extern const char* const kCalibrateHelp;
extern const char* const kWatchHelp;

}  // namespace quadgrasp::cli
