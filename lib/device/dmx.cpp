#include "device/dmx.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "device/dmx_ola.hpp"
#include "device/dmx_usb.hpp"

namespace rf {

namespace {
void put16(std::vector<uint8_t>& p, size_t at, int v) {
  p[at] = static_cast<uint8_t>(v >> 8), p[at + 1] = static_cast<uint8_t>(v);
}
void put32(std::vector<uint8_t>& p, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) p[at + k] = static_cast<uint8_t>(v >> (24 - 8 * k));
}
}  // namespace

std::vector<uint8_t> e131_packet(const Universe& u, int universe, uint8_t sequence, const std::array<uint8_t, 16>& cid,
                                 const std::string& source_name, uint8_t priority) {
  if (universe < 1 || universe > 63999)
    throw Error("", "universe", "E1.31 universes are 1-63999, not " + std::to_string(universe));
  std::vector<uint8_t> p(638, 0);
  // root layer
  put16(p, 0, 0x0010);  // preamble size
  put16(p, 2, 0x0000);  // post-amble size
  std::memcpy(&p[4], "ASC-E1.17\0\0\0", 12);
  put16(p, 16, 0x7000 | (638 - 16));  // flags and length
  put32(p, 18, 0x00000004);           // VECTOR_ROOT_E131_DATA
  std::memcpy(&p[22], cid.data(), 16);
  // framing layer
  put16(p, 38, 0x7000 | (638 - 38));
  put32(p, 40, 0x00000002);  // VECTOR_E131_DATA_PACKET
  std::strncpy(reinterpret_cast<char*>(&p[44]), source_name.c_str(), 63);
  p[108] = priority;
  put16(p, 109, 0);  // synchronization address
  p[111] = sequence;
  p[112] = 0;  // options
  put16(p, 113, universe);
  // DMP layer
  put16(p, 115, 0x7000 | (638 - 115));
  p[117] = 0x02;       // VECTOR_DMP_SET_PROPERTY
  p[118] = 0xa1;       // address type and data type
  put16(p, 119, 0);    // first property address
  put16(p, 121, 1);    // address increment
  put16(p, 123, 513);  // property value count: start code + 512
  p[125] = 0;          // start code
  std::memcpy(&p[126], u.data(), 512);
  return p;
}

std::vector<uint8_t> artdmx_packet(const Universe& u, int port_address, uint8_t sequence) {
  if (port_address < 0 || port_address > 32767) throw Error("", "universe", "Art-Net port-addresses are 0-32767");
  std::vector<uint8_t> p(18 + 512, 0);
  std::memcpy(&p[0], "Art-Net\0", 8);
  p[8] = 0x00, p[9] = 0x50;  // OpCode ArtDmx 0x5000, little-endian
  p[10] = 0, p[11] = 14;     // protocol version 14
  p[12] = sequence;
  p[13] = 0;                                                 // physical
  p[14] = static_cast<uint8_t>(port_address & 0xff);         // SubUni
  p[15] = static_cast<uint8_t>((port_address >> 8) & 0x7f);  // Net
  p[16] = 512 >> 8, p[17] = 512 & 0xff;                      // length, big-endian
  std::memcpy(&p[18], u.data(), 512);
  return p;
}

DmxTarget parse_dmx_target(const std::string& spec) {
  DmxTarget t;
  t.spec = spec;
  if (spec == "sim" || spec.rfind("sim:", 0) == 0) return t;
  if (spec == "udmx") {
    t.kind = DmxTarget::udmx;
    return t;
  }
  if (spec == "enttec" || spec.rfind("enttec:", 0) == 0) {
    t.kind = DmxTarget::enttec, t.host = spec.size() > 7 ? spec.substr(7) : "";
    return t;
  }
  const std::string expected =
      "\"" + spec +
      "\" is not sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE], udmx or enttec[:SERIAL]";
  auto number = [&](const std::string& text) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != 0 || v < 0 || v > 2147483647)
      throw Error("", "--dmx", expected + " (the universe is a number)");
    return static_cast<int>(v);
  };
  if (spec == "ola" || spec.rfind("ola:", 0) == 0) {
    t.kind = DmxTarget::ola;
    if (spec.size() > 4) t.universe = number(spec.substr(4));
    return t;
  }
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  if ((kind != "sacn" && kind != "artnet") || colon == std::string::npos || colon + 1 == spec.size())
    throw Error("", "--dmx", expected);
  t.kind = kind == "sacn" ? DmxTarget::sacn : DmxTarget::artnet;
  std::string rest = spec.substr(colon + 1);
  t.universe = t.kind == DmxTarget::sacn ? 1 : 0;
  const auto c2 = rest.rfind(':');
  if (c2 != std::string::npos) t.universe = number(rest.substr(c2 + 1)), rest.resize(c2);
  t.host = rest;
  return t;
}

namespace {
void send_udp(const DmxTarget& t, const Universe& u, uint8_t sequence) {
  std::array<uint8_t, 16> cid{{'r', 'f', '-', 'd', 'm', 'x', '-', 'a', 'i', 'm', 0, 0, 0, 0, 0, 1}};
  const std::vector<uint8_t> p = t.kind == DmxTarget::sacn ? e131_packet(u, t.universe, sequence, cid, "rf dmx-aim")
                                                           : artdmx_packet(u, t.universe, sequence);
  addrinfo hints{}, *res = nullptr;
  hints.ai_family = AF_INET, hints.ai_socktype = SOCK_DGRAM;
  const std::string port = t.kind == DmxTarget::sacn ? "5568" : "6454";
  const int rc = getaddrinfo(t.host.c_str(), port.c_str(), &hints, &res);
  if (rc != 0) throw Error(t.host, "", std::string("cannot resolve the DMX receiver: ") + gai_strerror(rc));
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) {
    freeaddrinfo(res);
    throw Error(t.host, "", std::string("cannot open a UDP socket: ") + std::strerror(errno));
  }
  const ssize_t n = sendto(fd, p.data(), p.size(), 0, res->ai_addr, res->ai_addrlen);
  const int err = errno;
  close(fd);
  freeaddrinfo(res);
  if (n != static_cast<ssize_t>(p.size()))
    throw Error(t.host, "", std::string("cannot send the DMX frame: ") + std::strerror(err));
}
}  // namespace

DmxLink::DmxLink(const DmxTarget& t, uint8_t sequence, double keep_alive_s)
    : t_(t), keep_alive_s_(keep_alive_s), sequence_(sequence) {
  if (t_.kind == DmxTarget::ola) ola_ = ola_connect(t_.universe);
  if (t_.needs_refresh() && keep_alive_s_ > 0) thread_ = std::thread([this] { keep_alive(); });
}

DmxLink::~DmxLink() {
  {
    std::lock_guard<std::mutex> g(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DmxLink::put(const Universe& u, uint8_t sequence) {
  switch (t_.kind) {
    case DmxTarget::sim: return;
    case DmxTarget::udmx: return send_udmx(u);
    case DmxTarget::enttec: return send_enttec(u, t_.host);
    case DmxTarget::ola: return ola_send(*ola_, u);
    case DmxTarget::sacn:
    case DmxTarget::artnet: return send_udp(t_, u, sequence);
  }
}

void DmxLink::send(const Universe& u) {
  check();
  std::lock_guard<std::mutex> g(m_);
  const uint8_t next = static_cast<uint8_t>(sequence_ + 1);
  put(u, next);  // throws: nothing changes
  sequence_ = next, last_ = u, sent_ = true;
}

void DmxLink::check() {
  std::lock_guard<std::mutex> g(m_);
  if (!failure_.empty()) throw Error(t_.spec, "", "the DMX frame was not kept alive: " + failure_);
}

uint8_t DmxLink::sequence() const {
  std::lock_guard<std::mutex> g(m_);
  return sequence_;
}

void DmxLink::keep_alive() {
  std::unique_lock<std::mutex> g(m_);
  while (!stop_) {
    cv_.wait_for(g, std::chrono::duration<double>(keep_alive_s_), [this] { return stop_; });
    if (stop_ || !sent_ || !failure_.empty()) continue;
    try {
      const uint8_t next = static_cast<uint8_t>(sequence_ + 1);
      send_udp(t_, last_, next);
      sequence_ = next;
    } catch (const std::exception& e) {
      failure_ = e.what();
    }
  }
}

}  // namespace rf
