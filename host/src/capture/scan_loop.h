// The capture itself: for each missing shot of a scan folder, move (or, in continuous mode, wait
// for the spinning platter's `@pos`), settle, trigger, check, re-shoot when needed, and commit the
// image and its journal record before going on.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "camera/camera.h"
#include "capture/shot_check.h"
#include "capture/turntable.h"
#include "scanfolder/scan_writer.h"

namespace capture {

// A shot could not be taken after every re-shoot; the folder holds every shot before it.
class ShotFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScanOptions {
  int settle_ms = 0;  // after `@done`, on top of the firmware's own settle time
  int reshoots = 3;
  CheckPolicy checks;
  double spin_rpm = 1.0;  // continuous mode
  bool home = false;      // HOME before the first shot
  std::function<bool()> stop_requested = [] { return false; };
  // After each committed shot: the folder (with the shot) and seconds since the run began.
  std::function<void(const scanfolder::ScanFolder&, double)> on_shot =
      [](const scanfolder::ScanFolder&, double) {};
};

// Where the time of a run went, measured on the host (seconds, summed over shots).
struct PhaseTimes {
  double move = 0;     // MOVE sent to `@done` received (firmware settle included)
  double settle = 0;   // the host's extra settle
  double capture = 0;  // trigger to image received (exposure and transfer)
  double host = 0;     // checks, writes, journal, everything else
};

struct ScanSummary {
  int taken = 0;     // shots committed in this run
  int reshoots = 0;  // captures taken again
  bool interrupted = false;
  bool complete = false;
  double seconds = 0;
  double max_angle_error_deg = 0;  // |reported - commanded| over this run's shots
  PhaseTimes phases;
};

// Takes every missing shot; on Ctrl-C (stop_requested) stops the turntable and returns with
// `interrupted` set. Throws ShotFailed, board/serial errors; the folder stays consistent.
ScanSummary run_capture(scanfolder::ScanFolder& folder, Turntable& turntable,
                        camera::Camera& camera, const ScanOptions& options);

}  // namespace capture
