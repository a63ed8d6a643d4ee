// Test helper: the firmware core on the fake HAL, driven through its real entry points, with
// the board's output parsed into lines.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "fake_hal.h"

namespace test {

// One line the board sent, split into its parts.
struct Msg {
  std::string word;
  bool has_seq = false;
  int seq = -1;
  std::map<std::string, std::string> kv;
  std::vector<std::string> bare;
  std::string raw;

  bool has(const std::string& key) const { return kv.count(key) != 0; }
  std::string get(const std::string& key) const;
  long num(const std::string& key) const;    // integer value; fails the test when absent
  long milli(const std::string& key) const;  // "4.500" as 4500
};

// Adds a valid *hh checksum and line end to a command body.
std::string framed(const std::string& body);

class Board {
 public:
  // Fresh board: EEPROM erased (or kept), setup() run, boot lines collected.
  explicit Board(bool keep_eeprom = false, bool watchdog_reset = false);

  // Sends bytes through the receive ISR entry point, without running time.
  void bytes(const std::string& raw);
  // Sends a command line ("N5 MOVE deg=90", framed with a checksum unless raw) and runs time
  // until its reply; returns the reply. Events that arrive meanwhile are kept.
  Msg command(const std::string& body, bool with_checksum = true);
  // Runs time; collects lines.
  void run_ms(uint32_t ms);
  // Runs until an event with this word arrives (or fails after max_ms); returns it.
  Msg wait_event(const std::string& word, uint32_t max_ms = 60000);
  // Every line received so far that starts with `word`, removed from the backlog.
  std::vector<Msg> take(const std::string& word);
  // Lines received and not yet taken.
  std::vector<Msg>& lines() { return lines_; }
  // STATUS as a message.
  Msg status();

 private:
  void collect();
  std::vector<Msg> lines_;
  std::string partial_;
};

}  // namespace test
