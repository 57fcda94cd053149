// DMX out (paper section 5): a universe of 512 channels to the rig.
//   sim:STATE           the virtual rig: the universe is written into the rig state file it reads (rig-state.json)
//   sacn:HOST[:UNIV]    E1.31 (streaming ACN) unicast to HOST, UDP 5568
//   artnet:HOST[:UNIV]  Art-Net ArtDmx unicast to HOST, UDP 6454 (UNIV: the 15-bit port-address)
//   udmx, enttec[:SERIAL]  USB interfaces (dmx_usb.hpp)
//   ola[:UNIV]          OLA's olad on this machine (dmx_ola.hpp), which sends the universe on to its outputs
// Packets are built by pure functions (tested byte by byte against the standards' layouts).
#pragma once
#include <array>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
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
  enum Kind { sim, sacn, artnet, udmx, enttec, ola } kind = sim;
  std::string host;  // sacn / artnet; enttec: the serial number wanted ("" = any)
  int universe = 1;  // E1.31 and OLA universes count from 1; Art-Net port-addresses from 0
  std::string spec;  // as given, for messages
  // Network DMX is not repeated by the receiver: a node that hears nothing for 2.5 s (E1.31's network data loss
  // timeout; Art-Net nodes much the same) drops the source, and its heads go dark or to their fail-safe.
  bool needs_refresh() const { return kind == sacn || kind == artnet; }
};
DmxTarget parse_dmx_target(const std::string& spec);

struct OlaConnection;
struct OlaClose {
  void operator()(OlaConnection* c) const;
};

// The DMX output of one process. send() puts a frame on the wire and returns once it is out (USB: transferred;
// OLA: olad accepted it; sim: nothing to send, the caller records the universe). For network DMX a thread resends
// the last frame every keep_alive_s (with the sequence number counting, as receivers drop repeated numbers) for as
// long as the link lives, so the heads keep their light through settles and brackets; a resend that fails is
// reported by the next send() or check(). USB widgets repeat the last frame by themselves, and olad refreshes
// every output it drives, so neither needs it.
class DmxLink {
 public:
  DmxLink(const DmxTarget& t, uint8_t sequence, double keep_alive_s = 1.0);
  ~DmxLink();
  DmxLink(const DmxLink&) = delete;
  DmxLink& operator=(const DmxLink&) = delete;
  void send(const Universe& u);
  // Throws the keep-alive's first failure, if any.
  void check();
  uint8_t sequence() const;  // of the last frame sent
  const DmxTarget& target() const { return t_; }
  // Whether the frame may have lapsed before this link existed (network DMX: between two processes): then a head
  // may have gone to its fail-safe and the first aim waits for the worst travel.
  bool may_have_lapsed() const { return t_.needs_refresh(); }

 private:
  void put(const Universe& u, uint8_t sequence);
  void keep_alive();
  DmxTarget t_;
  double keep_alive_s_;
  std::unique_ptr<OlaConnection, OlaClose> ola_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  Universe last_{};
  bool sent_ = false, stop_ = false;
  uint8_t sequence_;
  std::string failure_;
  std::thread thread_;
};

}  // namespace rf
