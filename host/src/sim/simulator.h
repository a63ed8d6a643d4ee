// The virtual turntable behind a pseudo-terminal: the firmware (the host-built core, or the real
// .elf in simavr) drives the platter physics in simulated time locked to wall time, times a
// speed-up factor; serial, reset and unplug faults on the way. Runs on its own thread (start/stop)
// or on the caller's (run). The host-built core is global state: one Simulator per process at a
// time (scanhost sim is one process; scan --sim may run one on a thread).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "profile/machine_profile.h"
#include "sim/camera_server.h"
#include "sim/platter_history.h"
#include "sim/platter_physics.h"
#include "sim/render_camera.h"
#include "sim/scene.h"
#include "sim/serial_faults.h"

namespace sim {

class Chip;
class PtyMaster;

// The virtual camera on the platter's true angle, served over the network camera protocol.
struct SimCameraOptions {
  bool enabled = false;
  SceneOptions scene;
  CameraSettings settings;
  CameraServerOptions server;  // port 0: any free port (Simulator::camera_port())
};

struct SimOptions {
  profile::MachineProfile profile;
  PlatterParams platter;
  MechanicalFaults mechanical;
  SerialFaultRates serial;  // applied to both directions, each with its own counts
  uint64_t seed = 1;
  std::string link;                 // stable symbolic link to the pty ("" for none)
  double speedup = 1;               // simulated seconds per wall-clock second
  std::string firmware_elf;         // real-binary mode; "" runs the host-built core
  std::vector<double> unplug_at_s;  // simulated times of USB unplugs...
  double unplug_for_s = 2;          // ...and how long each lasts
  std::vector<double> reset_at_s;   // simulated times of chip resets
  int64_t reset_after_steps = -1;   // one reset once the motor has made this many net steps
  uint16_t pot = 512;               // potentiometer on A0, 0..1023
  std::vector<double> estop_at_s;   // simulated times the e-stop button is pressed...
  double estop_for_s = 1;           // ...and how long each press lasts (negative: for good)
  // The EEPROM's image (1024 bytes): loaded at start when the file exists, written when the
  // firmware changes it and at stop. "" keeps it in memory only (erased, all 0xFF, at start).
  std::string eeprom_file;
  bool reset_on_open = true;  // a client opening the pty resets the chip, as DTR does on a UNO
  SimCameraOptions camera;
};

struct SimStats {
  double time_s = 0;
  double platter_deg = 0;       // true angle
  int64_t commanded_steps = 0;  // what the firmware's coil patterns asked for
  int64_t lost_steps = 0;       // commanded minus true rotor position
  int64_t injected_lost_steps = 0;
  bool stalled = false;
  bool home = false;
  int32_t encoder = 0;
  uint32_t resets = 0;       // chip resets of any cause but a client's connection
  uint32_t connections = 0;  // clients that opened the pty (each one reset the chip)
  bool estop = false;        // the e-stop button is pressed
  uint32_t unplugs = 0;
  bool plugged = true;
  std::string device;
  SerialFaultCounts to_board, from_board;
  uint64_t unread_bytes_lost = 0;  // board output nobody read (no client, or pty full)
};

class Simulator {
 public:
  // Throws std::runtime_error / std::invalid_argument for bad options or a pty that cannot open.
  explicit Simulator(const SimOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Runs the loop on a thread of its own until stop().
  void start();
  // Runs the loop on the caller's thread until stop() (from another thread or a signal handler's
  // flag polled by `keep_running`).
  void run(const std::atomic<bool>* keep_running = nullptr);
  void stop();

  std::string device() const;  // the pty now, e.g. /dev/pts/4 ("" while unplugged)
  const std::string& link() const { return options_.link; }
  // The platter's true angle over simulated time, for the virtual camera.
  const PlatterClock& clock() const { return history_; }
  SimStats stats() const;
  // The camera server's TCP port, 0 without a camera.
  uint16_t camera_port() const;
  // The virtual camera (scene, intrinsics) for ground truth; null without one.
  const VirtualCamera* camera() const { return camera_.get(); }
  CameraServerCounts camera_counts() const;

  // Faults on demand, between two of the loop's slices.
  void unplug_for(double seconds);
  void reset_chip();
  void set_pot(uint16_t value);
  void set_estop(bool pressed);

 private:
  void loop(const std::atomic<bool>* keep_running);
  void slice(uint64_t end);
  void scheduled_faults(double t);
  void unplug_locked(double seconds);
  void pump_output(uint64_t end);
  void load_eeprom();
  void save_eeprom_locked();

  SimOptions options_;
  std::unique_ptr<Platter> platter_;
  std::unique_ptr<Chip> chip_;
  std::unique_ptr<PtyMaster> pty_;
  PlatterHistory history_;
  SerialFaults to_board_, from_board_;

  mutable std::mutex mutex_;  // held by the loop for each slice and by the accessors
  std::atomic<bool> running_{false};
  std::thread thread_;
  uint64_t cycle_ = 0;
  size_t next_unplug_ = 0, next_reset_ = 0;
  double replug_at_s_ = -1;
  bool step_reset_done_ = false;
  uint32_t unplugs_ = 0;
  size_t next_estop_ = 0;
  double estop_release_at_s_ = -1;
  bool estop_ = false;
  uint32_t connections_ = 0;
  uint32_t uncounted_resets_ = 0;  // the EEPROM load's and the connections'
  std::vector<uint8_t> saved_eeprom_;
  bool eeprom_error_shown_ = false;
  uint64_t unread_lost_ = 0;
  // Last, so that they stop before the clock they read goes away.
  std::unique_ptr<VirtualCamera> camera_;
  std::unique_ptr<CameraServer> server_;
};

}  // namespace sim
