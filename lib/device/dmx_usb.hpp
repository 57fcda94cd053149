// USB DMX interfaces through libusb (paper section 5's rig: a PC and a DMX interface).
//   udmx            Anyma uDMX (16c0:05dc): one vendor control transfer, request 2 (set channel range),
//                   wValue = channels, wIndex = the first channel, the values as data
//   enttec[:SERIAL] Enttec DMX USB Pro, an FTDI FT232R (0403:6001) whose sysfs strings name it (manufacturer
//                   "ENTTEC", product "DMX USB PRO"; SERIAL picks one of several): FTDI reset, purge and latency
//                   requests; then "Get Widget Parameters" (label 3) on bulk endpoint 2, whose reply on endpoint
//                   0x81 (FTDI: 2 status bytes before every 64-byte packet's payload) proves it is a DMX USB Pro
//                   (an Open DMX USB, an FTDI cable under the same name, never answers and would put the framing
//                   on the DMX line); then the framed packet 0x7E, label 6, length LSB MSB, start code 0 + 512
//                   slots, 0xE7 on bulk endpoint 2
// No device, no permission, a device gone mid-session: one clear error (the session stays resumable: the rig
// state is written only after a frame was sent). Transfers that time out are retried twice.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "device/dmx.hpp"

namespace rf {

// The Enttec "Output Only Send DMX Packet" (label 6) message for a universe.
std::vector<uint8_t> enttec_packet(const Universe& u);

// What an FTDI chip's bulk IN transfer carries: each 64-byte USB packet starts with 2 modem and line status
// bytes, which are not data.
std::vector<uint8_t> ftdi_payload(const uint8_t* data, int length);

// The Enttec widget's reply to label 3 in a payload (bytes before it skipped): firmware version, DMX break and
// mark-after-break in units of 10.67 us, output rate in frames per second. found = false while incomplete.
struct EnttecParams {
  bool found = false;
  int firmware = 0, break_time = 0, mab_time = 0, rate_hz = 0;
};
EnttecParams enttec_params(const std::vector<uint8_t>& payload);

void send_udmx(const Universe& u);
void send_enttec(const Universe& u, const std::string& serial);

}  // namespace rf
