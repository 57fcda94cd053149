// DMX out (paper section 5): a universe of 512 channels to the rig.
//   sim:STATE           the virtual rig: the universe is written into the rig state file it reads (rig-state.json)
//   sacn:HOST[:UNIV]    E1.31 (streaming ACN) unicast to HOST, UDP 5568
//   artnet:HOST[:UNIV]  Art-Net ArtDmx unicast to HOST, UDP 6454 (UNIV: the 15-bit port-address)
//   udmx, enttec[:SERIAL]  USB interfaces (dmx_usb.hpp)
// Packets are built by pure functions (tested byte by byte against the standards' layouts).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rf {

using Universe = std::array<uint8_t, 512>;

// ANSI E1.31-2018: root layer (ACN packet identifier, CID), framing layer (source name, priority, sequence,
// universe), DMP layer (start code 0 + 512 slots): 638 bytes.
std::vector<uint8_t> e131_packet(const Universe& u, int universe, uint8_t sequence, const std::array<uint8_t, 16>& cid,
                                 const std::string& source_name, uint8_t priority = 100);
// Art-Net 4 ArtDmx: "Art-Net\0", OpCode 0x5000 (little-endian), protocol 14, sequence, physical, port-address
// (SubUni, Net), length 512 (big-endian), data: 530 bytes.
std::vector<uint8_t> artdmx_packet(const Universe& u, int port_address, uint8_t sequence);

struct DmxTarget {
  enum Kind { sim, sacn, artnet, udmx, enttec } kind = sim;
  std::string host;  // sacn / artnet; enttec: the serial number wanted ("" = any)
  int universe = 1;  // E1.31 universes count from 1; Art-Net port-addresses from 0
};
DmxTarget parse_dmx_target(const std::string& spec);

// Sends one frame (UDP for sacn / artnet; sim writes nothing here: the caller records the universe).
// `sequence` is the E1.31 / Art-Net sequence number (receivers drop packets that go backwards).
void send_dmx(const DmxTarget& t, const Universe& u, uint8_t sequence);

}  // namespace rf
