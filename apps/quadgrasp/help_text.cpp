#include "help_text.hpp"

namespace quadgrasp::cli {

#define QUADGRASP_PLANNER_OPTIONS                                                              \
  "Gripper (lengths in pixels, e.g. 24 or 24px, or in mm, e.g. 6mm, with --mm-per-px):\n"      \
  "  --max-opening L     widest jaw opening (default 160 px)\n"                                \
  "  --finger-width L    finger extent across the grasp axis (default 24 px)\n"                \
  "  --finger-depth L    finger extent along the grasp axis (default 12 px)\n"                 \
  "  --clearance L       opening beyond each contact while approaching (default 2 px)\n"       \
  "  --mm-per-px S       millimetres per pixel of the frame\n"                                 \
  "Planner:\n"                                                                                  \
  "  --threshold V|otsu  fixed grey threshold 0..254, or Otsu's (default otsu)\n"              \
  "  --polarity P        auto (from the frame border), brighter or darker part (default auto)\n" \
  "  --min-area PX       smallest part in px; smaller specks are ignored (default 10)\n"      \
  "  --median auto|off|R median clean-up of a noisy photo before the threshold: auto\n"     \
  "                      a 5x5 median only when the frame looks noisy (many specks),\n"     \
  "                      off, or R = 1..3 on every frame ((2R+1)^2 window; 0 = off)\n"     \
  "                      (default auto)\n"                                                   \
  "  --part largest|all|nearest X,Y  the part to plan: the largest wholly in view, every\n" \
  "                      part as well (all), or the one nearest the pixel X,Y (default\n"     \
  "                      largest)\n"                                                           \
  "  --roi X,Y,W,H       choose only parts with a pixel in this rectangle (default: frame)\n" \
  "  --part-fallbacks N  parts after the chosen one tried when it has no grasp, 0..3\n"       \
  "                      (default 3)\n"                                                        \
  "  --bound X           upper bound on an acceptable cost (default 0.8)\n"                    \
  "  --weights a,b,c     cost weights of curvature, parallelism, centre distance\n"            \
  "                      (default 0.45,0.40,0.15)\n"                                           \
  "  --max-level N       deepest quadtree level searched, 1..12 (default 10)\n"                \
  "  --max-contacts N    work budget: first contacts one plan may examine before it ends\n"   \
  "                      as budget spent, 1..1000000 (default 768)\n"                        \
  "  --next-level-check photos|off|always  search one level past the first that yields\n"    \
  "                      a grasp and keep the cheaper: on photos that needed no noise\n"      \
  "                      clean-up, never (the paper's early stopping) or on every frame\n"   \
  "                      (default photos)\n"                                                  \
  "  --alternatives K    runner-up grasps to report, 0..4 (default 4)\n"                       \
  "  --exhaustive        try every boundary pixel instead of the quadtree (slow reference)\n"  \
  "  --calibration FILE  image pixels to robot millimetres (quadgrasp calibrate writes it):\n" \
  "                      the grasp also gets its robot-frame centre, angle and width\n"      \
  "  --downscale N       plan the frame averaged over NxN blocks, 1..8 (a frame above the\n"   \
  "                      capacity); the grasp is reported in the original frame's pixels\n"  \
  "  --config FILE       settings from FILE: 'key = value' lines with the option names\n"      \
  "                      above (max-opening = 40mm), '#' comments; the command line wins\n"

#define QUADGRASP_CAMERA_OPTIONS                                                               \
  "Camera (Video4Linux2, GREY or YUYV; docs/camera.md):\n"                                     \
  "  --camera DEV        plan on frames of the camera DEV (e.g. /dev/video0)\n"               \
  "  --camera-size WxH   ask the camera for this frame size (default: as it is set)\n"         \
  "  --camera-timeout MS longest wait for a frame (default 2000)\n"

#define QUADGRASP_EXIT_STATUS                                                                  \
  "Exit status:\n"                                                                              \
  "  0  a grasp was planned\n"                                                                  \
  "  1  no grasp: none acceptable, no part in view, or the part is clipped by the frame\n"       \
  "  2  bad input or usage: unreadable or malformed image, bad option or config file,\n"       \
  "     output file not writable (one line on stderr says which and why)\n"

const char* const kMainHelp =
    "quadgrasp: plans parallel-jaw grasps on images of planar parts (Stanley, Wu & Gruver 2000)\n"
    "\n"
    "Usage:\n"
    "  quadgrasp plan IMAGE.pgm [options]           plan one image, print a summary or --json\n"
    "  quadgrasp batch DIR|FILES... [options]       plan many images, print a summary\n"
    "  quadgrasp plan --camera /dev/videoN [options] plan the next frame of a camera\n"
    "  quadgrasp watch --camera /dev/videoN [options]\n"
    "                                               plan every frame, one line a frame\n"
    "  quadgrasp pick IMAGE.pgm --mm-per-px S (--sim | --can IFACE --node N) [options]\n"
    "                                               plan, then grasp with a simulated or a\n"
    "                                               CANopen gripper\n"
    "  quadgrasp calibrate PAIRS [--model affine|homography] [--out FILE]\n"
    "                                               fit pixels to robot millimetres\n"
    "  quadgrasp --help | COMMAND --help | --version\n"
    "\n"
    "Images are PGM (P5 or P2, maxval 1..65535). Coordinates are pixels: x right, y down,\n"
    "origin at the centre of the top-left pixel.\n"
    "\n" QUADGRASP_EXIT_STATUS
    "  3  pick only: the gripper faulted or the grasp failed\n";

const char* const kPlanHelp =
    "Usage: quadgrasp plan IMAGE.pgm [options]\n"
    "       quadgrasp plan --camera /dev/videoN [options]\n"
    "\n"
    "Plans one grasp on IMAGE.pgm, or on the next frame of a camera, and prints a short summary.\n"
    "\n"
    "Output:\n"
    "  --json              print exactly one JSON object instead (docs/host-port.md):\n"
    "                      status ok|no_grasp|no_part|clipped|error, detail (the planner's\n"
    "                      status), image, grasp (null unless ok), alternatives, level,\n"
    "                      candidates, rejected, part, time_us\n"
    "  --overlay OUT.ppm   picture of the plan: part, boundary, contacts, fingers, axis\n"
    "  --overlay-windows   also draw the quadtree windows examined, one colour per level\n"
    "  --encoded OUT.pgm   the boundary image: 0 outside, 255 inside, 1..254 the boundary's\n"
    "                      orientation\n"
    "\n" QUADGRASP_CAMERA_OPTIONS "\n" QUADGRASP_PLANNER_OPTIONS "\n" QUADGRASP_EXIT_STATUS
    "     (a camera: no such device, not a capture device, format not offered, no frame in\n"
    "     time, device gone)\n";

const char* const kBatchHelp =
    "Usage: quadgrasp batch DIR|FILES... [options]\n"
    "\n"
    "Plans every image (a folder stands for its *.pgm files, sorted by name), shows progress\n"
    "on a terminal, and ends with a summary: ok / no grasp / errors, median and max time.\n"
    "\n"
    "Output:\n"
    "  --csv OUT.csv       one row per image\n"
    "  --jsonl OUT.jsonl   one 'plan --json' object per line (graspeval batch-check reads it)\n"
    "  --quiet             no progress and no per-image error lines, the summary only\n"
    "\n" QUADGRASP_PLANNER_OPTIONS
    "\n"
    "Exit status:\n"
    "  0  every image was read and planned (whatever the outcome)\n"
    "  2  bad usage, or at least one image could not be read (each is named on stderr)\n";

const char* const kCalibrateHelp =
    "Usage: quadgrasp calibrate PAIRS [--model affine|homography] [--out FILE]\n"
    "\n"
    "Fits a map from image pixels to robot millimetres by least squares. PAIRS has one pair\n"
    "a line, 'u v x y': a pixel (u right, v down) and where the robot measured that point\n"
    "on the work plane, in mm; '#' starts a comment. An affine map (camera looking straight\n"
    "down) needs 3 pairs, a homography (tilted camera) 4; more are averaged by least squares.\n"
    "Prints each pair's residual and the calibration, or writes it to --out FILE; give it to\n"
    "plan, batch or pick with --calibration FILE.\n"
    "\n"
    "Exit status:\n"
    "  0  fitted\n"
    "  2  bad usage, an unreadable pairs file, or pairs that determine no map (too few,\n"
    "     all on one line, three of four on one line)\n";

const char* const kPickHelp =
    "Usage: quadgrasp pick IMAGE.pgm --mm-per-px S (--sim | --can IFACE --node N) [options]\n"
    "\n"
    "Plans a grasp, opens the gripper to the planned width plus the clearance on each side,\n"
    "prints the grasp pose, closes on the part and reports: gripped, no part, or a fault.\n"
    "With --can the drive is brought up once, and the session ends by --on-exit.\n"
    "SIGINT (Ctrl-C) or SIGTERM during the pick stops the jaws at once (the CAN drive by\n"
    "quick stop), reports where, and ends the session by --on-exit without moving the jaws\n"
    "again (release only disables the drive); a further signal cuts the exit short.\n"
    "\n"
    "Gripper:\n"
    "  --sim               a simulated gripper (logs its commands, models jaw travel)\n"
    "  --can IFACE --node N  a CANopen CiA 402 gripper, node N, on SocketCAN interface IFACE\n"
    "  --speed MM/S        closing and opening speed (default 50)\n"
    "  --force F           force limit, share of the maximum 0..1 (default 0.5)\n"
    "  --epsilon MM        accepted deviation from the planned width, each way (default 1)\n"
    "  --timeout-ms T      longest close (default 5000)\n"
    "  --on-exit hold|release  what the drive does once this program has ended (default hold):\n"
    "                      hold: stays enabled, jaws keep their grip, it stops watching for\n"
    "                      this program's heartbeat (no quick stop, the part does not drop);\n"
    "                      release: opens to --release-width, then is disabled (no torque)\n"
    "  --release-width MM  opening for --on-exit release (default the approach opening)\n"
    "  --stroke MM         widest opening (default 100 simulated, 70 CAN)\n"
    "  --part-width MM     simulated gripper: true width of the part between the jaws\n"
    "                      (default: the planned width)\n"
    "  --no-part           simulated gripper: nothing between the jaws\n"
    "  --real-time         simulated gripper: its jaws move at wall-clock pace, so that a\n"
    "                      Ctrl-C can be tried during a motion\n"
    "CAN gripper (as quadgrasp-can-gripper takes them; check the drive's EDS):\n"
    "  --counts-per-mm C   position counts per mm of jaw opening (default 1000)\n"
    "  --max-speed MM/S    fastest jaw speed, the drive's profile velocity (default 80)\n"
    "  --acceleration MM/S2  profile acceleration and deceleration (default 300)\n"
    "  --homing-method M   CiA 402 homing method run at bring-up; 0 none (default 0)\n"
    "  --homing-speed MM/S homing speed (default 20)\n"
    "  --sdo-timeout-ms T, --heartbeat-timeout-ms T, --drive-consumer-timeout-ms T\n"
    "                      bus timing for loaded or emulated hosts (default 50, 150, 250)\n"
    "Each gripper option may also come from --config FILE under its name (on-exit = release).\n"
    "\n" QUADGRASP_PLANNER_OPTIONS
    "\n"
    "Exit status:\n"
    "  0  gripped\n"
    "  1  no grasp planned, or the jaws closed on nothing\n"
    "  2  bad input or usage, a bad gripper setting included\n"
    "  3  the gripper faulted, could not be reached, the grasp failed, or the session could\n"
    "     not be ended as --on-exit says\n"
    "  130, 143  stopped by SIGINT, SIGTERM (128 + the signal, as a shell reports it)\n";

const char* const kWatchHelp =
    "Usage: quadgrasp watch --camera /dev/videoN [options]\n"
    "\n"
    "Plans every frame of a live camera and prints one line a frame: its number, the status\n"
    "(ok, no_grasp, no_part, clipped, error), the grasp (centre, angle, width, cost), the\n"
    "latency from the frame's capture to the end of its plan, and the plan's own time. Stops\n"
    "after --frames N, or on SIGINT (Ctrl-C) or SIGTERM, then prints a summary on stderr.\n"
    "\n"
    "Output:\n"
    "  --frames N          stop after N frames (default: run until stopped)\n"
    "  --json              one 'plan --json' object a frame, with \"frame\" and \"latency_ms\"\n"
    "  --overlay OUT.ppm   rewrite OUT.ppm with the picture of every Nth frame's plan\n"
    "  --overlay-every N   N for --overlay (default 1)\n"
    "\n" QUADGRASP_CAMERA_OPTIONS "\n" QUADGRASP_PLANNER_OPTIONS
    "\n"
    "Exit status:\n"
    "  0  stopped after --frames N, or by a signal (whatever each frame's outcome)\n"
    "  2  bad usage, the camera could not be opened, or it failed: no frame within the\n"
    "     timeout, device gone mid-stream, frame too large (one line on stderr)\n";

}  // namespace quadgrasp::cli
