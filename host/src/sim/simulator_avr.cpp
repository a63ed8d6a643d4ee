// The real firmware image on the simulated ATmega328P (host/src/simavr's SimulatedBoard): its
// L298N pins move the platter, the platter's switches and encoder drive its input pins.
#include <stdexcept>

#include "sim/simulator_chip.h"

#ifdef SCANNER_HAVE_SIMAVR
#include "simavr/simulated_board.h"

namespace sim {
namespace {

constexpr uint64_t kInputCycles = kCpuHz / 8000;  // inputs follow the platter every 125 µs

class AvrChip : public Chip {
 public:
  AvrChip(const std::string& elf_path, Platter& platter) : board_(elf_path), platter_(platter) {
    board_.on_uart_output([this](uint64_t cycle, uint8_t byte) { tx_.push_back({cycle, byte}); });
    board_.on_coils([this](uint64_t cycle, uint8_t coils) { platter_.set_bridge(cycle, coils); });
    board_.on_edge([this](const avrsim::PinEdge& edge) {
      if (edge.pin != avrsim::Output::kEna && edge.pin != avrsim::Output::kEnb) return;
      platter_.set_duty(edge.cycle, board_.level(avrsim::Output::kEna) ? 255 : 0,
                        board_.level(avrsim::Output::kEnb) ? 255 : 0);
    });
    update_inputs();
  }

  void run_to(uint64_t end) override {
    while (board_.cycle() < end) {
      const uint64_t n = std::min<uint64_t>(end - board_.cycle(), kInputCycles);
      if (!board_.run_for(n))
        throw std::runtime_error("the simulated CPU stopped: " + board_.stop_reason());
      platter_.advance_to(board_.cycle());
      update_inputs();
    }
  }
  void receive(uint8_t byte) override {
    const char c = static_cast<char>(byte);
    board_.uart_send(std::string_view(&c, 1));
  }
  void reset() override { board_.reset(); }
  void set_pot(uint16_t value) override {
    board_.set_adc_millivolts(0, static_cast<uint32_t>(value > 1023 ? 1023 : value) * 5000 / 1023);
  }
  void set_estop(bool pressed) override { board_.set_input(avrsim::Input::kEstop, !pressed); }
  std::vector<uint8_t> eeprom() const override { return board_.eeprom(); }
  void load_eeprom(const std::vector<uint8_t>& bytes) override { board_.set_eeprom(bytes); }
  uint32_t resets() const override { return board_.reset_count(); }

 private:
  // Home and e-stop read low when closed; the encoder's A and B follow its count in Gray code.
  void update_inputs() {
    board_.set_input(avrsim::Input::kHome, !platter_.home_active());
    const uint32_t quarter = static_cast<uint32_t>(platter_.encoder_count()) & 3;
    static const bool a_of[4] = {false, true, true, false}, b_of[4] = {false, false, true, true};
    board_.set_input(avrsim::Input::kEncoderA, a_of[quarter]);
    board_.set_input(avrsim::Input::kEncoderB, b_of[quarter]);
  }

  avrsim::SimulatedBoard board_;
  Platter& platter_;
};

}  // namespace

std::unique_ptr<Chip> make_avr_chip(const std::string& elf_path, Platter& platter) {
  return std::make_unique<AvrChip>(elf_path, platter);
}

}  // namespace sim

#else

namespace sim {

std::unique_ptr<Chip> make_avr_chip(const std::string&, Platter&) {
  throw std::runtime_error(
      "this scanhost was built without libsimavr: --firmware is unavailable "
      "(install simavr libsimavr-dev libelf-dev and rebuild)");
}

}  // namespace sim

#endif
