// The real turntable firmware (.elf) on a simulated ATmega328P at 16 MHz (libsimavr): UART0 as
// bytes in and out, edges of the L298N outputs with cycle stamps, and the board's inputs.
// Single-threaded: everything happens inside the run calls, on the caller's thread.
//
// A simulator driving platter physics from the real binary (issue 4) uses it like this:
//   SimulatedBoard board(elf);
//   PtyBridge bridge(board, link);  // UART0 on a pty
//   board.on_coils([&](uint64_t cycle, uint8_t in1_to_in4) { platter.coils(cycle, in1_to_in4); });
//   board.on_edge([&](const PinEdge& e) { platter.enable(e.cycle, e.pin, e.level); });
//   board.set_realtime(true);
//   while (running) {
//     bridge.pump();
//     board.run_for(kCpuHz / 1000);
//     platter.advance(board.cycle());
//   }
// with board.set_input(Input::kHome, ...) for the home switch and set_adc_millivolts(0, ...) for
// the potentiometer. Cycle stamps convert to seconds as cycle / kCpuHz. This API is stable.
#pragma once

#include <stdint.h>

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

struct avr_t;

namespace avrsim {

constexpr uint32_t kCpuHz = 16000000;

// Outputs that are recorded. IN1..IN4 are PC1..PC4; ENA and ENB are Timer2's OC2A (D11) and
// OC2B (D3); the status LED is D13.
enum class Output : uint8_t { kIn1, kIn2, kIn3, kIn4, kEna, kEnb, kLed };
constexpr int kOutputCount = 7;

// Inputs the harness drives, as electrical levels. Home and e-stop are active low (a closed
// switch reads low); all start high, i.e. released. Encoder A on D2, B on D4, home on D5,
// e-stop on D6.
enum class Input : uint8_t { kEncoderA, kEncoderB, kHome, kEstop };

struct PinEdge {
  uint64_t cycle;
  Output pin;
  bool level;
};

enum class ResetCause : uint8_t { kPowerOn, kExternal, kWatchdog };

// Names as printed by the CLI and in test messages: "IN1", "ENA", "watchdog", ...
const char* output_name(Output pin);
const char* reset_cause_name(ResetCause cause);

class SimulatedBoard {
 public:
  using EdgeListener = std::function<void(const PinEdge&)>;
  // IN1..IN4 as bits 0..3, once per change of the pattern (one port write).
  using CoilListener = std::function<void(uint64_t cycle, uint8_t coils)>;
  // `cycle` is when the byte's stop bit has ended on the wire, i.e. when the host has it.
  using UartListener = std::function<void(uint64_t cycle, uint8_t byte)>;
  using ResetListener = std::function<void(uint64_t cycle, ResetCause cause)>;

  // Loads the .elf into a fresh atmega328p; throws std::runtime_error saying why it cannot.
  explicit SimulatedBoard(const std::string& elf_path);
  ~SimulatedBoard();
  SimulatedBoard(const SimulatedBoard&) = delete;
  SimulatedBoard& operator=(const SimulatedBoard&) = delete;

  // Simulated CPU cycles since power-on (never goes back, not even across resets).
  uint64_t cycle() const;
  double seconds() const { return static_cast<double>(cycle()) / kCpuHz; }
  static uint64_t cycles_of(double seconds) { return static_cast<uint64_t>(seconds * kCpuHz); }

  // When on, the run calls never get ahead of wall-clock time (the chip runs at its real
  // speed); when off (the default) they run as fast as the host can.
  void set_realtime(bool on);

  // Runs `cycles` more cycles. False when the CPU has stopped for good (crashed, or slept
  // with interrupts off); the reason is in stop_reason().
  bool run_for(uint64_t cycles);
  // Runs until `done()` is true or `max_cycles` have passed; true when done() became true.
  // done() is checked after every UART byte, pin edge and reset, and every 4096 cycles.
  bool run_until(const std::function<bool()>& done, uint64_t max_cycles);
  // Empty while the CPU runs.
  const std::string& stop_reason() const { return stop_reason_; }

  // Queues bytes for the chip's receiver; they enter at the line's baud rate. Bytes sent while
  // the firmware has the receiver off wait for it (the real chip would drop them).
  void uart_send(std::string_view bytes);
  // Bytes queued and not yet on the wire.
  size_t uart_queued() const { return uart_queue_.size(); }
  // Cycles one byte takes on the wire (8N1, 10 bits) at the baud rate the firmware configured.
  // libsimavr itself paces UART bytes at 11 bit times, so sustained throughput in the simulator
  // is about 10 % below a real line's; single bytes are stamped with the 10-bit time.
  uint32_t uart_byte_cycles() const;

  // Listeners are called in the order added, from inside the run calls.
  void on_uart_output(UartListener listener) { uart_output_.push_back(std::move(listener)); }
  // Called for every byte as it starts on the wire to the chip.
  void on_uart_input(UartListener listener) { uart_input_.push_back(std::move(listener)); }
  void on_edge(EdgeListener listener) { edge_.push_back(std::move(listener)); }
  void on_coils(CoilListener listener) { coil_.push_back(std::move(listener)); }
  void on_reset(ResetListener listener) { reset_.push_back(std::move(listener)); }

  bool level(Output pin) const { return levels_[static_cast<int>(pin)]; }
  // IN1..IN4 as bits 0..3.
  uint8_t coils() const;

  void set_input(Input input, bool level);
  bool input(Input input) const;
  // Voltage on an ADC channel (A0 is the speed potentiometer), 0..5000 mV.
  void set_adc_millivolts(uint8_t channel, uint32_t millivolts);

  // The EEPROM's bytes (kept across resets, as on the chip); set_eeprom replaces them from the
  // first byte on, as a programmer would. Throws std::invalid_argument when they do not fit.
  std::vector<uint8_t> eeprom() const;
  void set_eeprom(const std::vector<uint8_t>& bytes);

  // Pulses the RESET pin.
  void reset();
  uint32_t reset_count() const { return reset_count_; }
  ResetCause last_reset_cause() const { return last_reset_cause_; }
  // Fault injection: the CPU jumps to an endless loop with interrupts off, as a firmware hang
  // would; only the watchdog can bring the board back.
  void hang();

 private:
  static void on_core_reset(avr_t* avr);
  void after_reset();
  void feed_uart();
  void pace();
  void follow_timer2_outputs();
  void set_output(Output pin, bool level);
  void set_coils(uint8_t coils);
  void apply_inputs(uint8_t bits);
  void install_hooks();

  avr_t* avr_ = nullptr;
  void (*core_reset_)(avr_t*) = nullptr;
  std::string stop_reason_;

  std::deque<uint8_t> uart_queue_;
  uint64_t rx_wire_free_at_ = 0;  // host -> chip line
  uint64_t tx_wire_free_at_ = 0;  // chip -> host line
  std::vector<UartListener> uart_output_;
  std::vector<UartListener> uart_input_;

  bool levels_[kOutputCount] = {};
  uint8_t inputs_port_d_;  // levels of the driven PORTD inputs
  uint8_t tccr2a_ = 0;     // last seen Timer2 control register A (which outputs it drives)
  std::vector<EdgeListener> edge_;
  std::vector<CoilListener> coil_;

  uint32_t reset_count_ = 0;
  ResetCause last_reset_cause_ = ResetCause::kPowerOn;
  bool external_reset_pending_ = false;
  std::vector<ResetListener> reset_;

  uint64_t events_ = 0;  // bumped by every byte, edge and reset, for run_until
  bool realtime_ = false;
  uint64_t realtime_start_cycle_ = 0;
  int64_t realtime_start_ns_ = 0;
};

}  // namespace avrsim
