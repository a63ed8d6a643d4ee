// The simulator's end of the mock serial port: a pseudo-terminal master (posix_openpt) in raw
// mode, with an optional stable symbolic link to its device. Unplugging closes it (the client
// sees a hang-up, as when a USB cable is pulled) and removes the link; plugging opens a new one
// and points the link at it. The master sees whether a client has the device open (no hang-up),
// so that opening the port can reset the board as a UNO's DTR line does.
#pragma once

#include <string>

namespace sim {

class PtyMaster {
 public:
  // Opens the first pty; throws std::runtime_error. An existing link is replaced only when it is
  // a symbolic link.
  explicit PtyMaster(const std::string& link_path = "");
  ~PtyMaster();
  PtyMaster(const PtyMaster&) = delete;
  PtyMaster& operator=(const PtyMaster&) = delete;

  // The device a client opens, e.g. /dev/pts/4 ("" while unplugged).
  const std::string& device() const { return device_; }
  const std::string& link() const { return link_; }
  bool plugged() const { return master_ >= 0; }
  // Looks whether a client has the device open now; true when one has opened it since the last
  // look (a connection). Output written while nobody has it open is dropped, as on a wire. A
  // close and a new open quicker than the simulator's next look count as one connection.
  bool poll_client();
  bool has_client() const { return client_; }

  // Waits up to timeout_ms for bytes from the client; true when some are waiting.
  bool wait_readable(int timeout_ms);
  // Everything the client has written, without waiting.
  std::string read_available();
  // Writes what the terminal takes now; returns how many bytes did not fit or found no client.
  size_t write(const std::string& bytes);

  void unplug();
  void plug();

 private:
  void update_link();

  std::string link_;
  std::string device_;
  int master_ = -1;
  bool client_ = false;
};

}  // namespace sim
