#include "device/dmx.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstring>
#include <vector>

#include "device/dmx_usb.hpp"

namespace rf {
namespace {

TEST(Dmx, E131PacketLayout) {
  Universe u{};
  u[0] = 7, u[511] = 9;
  const std::array<uint8_t, 16> cid{{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}};
  const std::vector<uint8_t> p = e131_packet(u, 3, 42, cid, "rf test");
  ASSERT_EQ(p.size(), 638u);
  EXPECT_EQ(p[1], 0x10);
  EXPECT_EQ(std::memcmp(&p[4], "ASC-E1.17\0\0\0", 12), 0);
  // flags (0x7) and lengths of the three layers, as every E1.31 data packet of 512 slots has them
  EXPECT_EQ(p[16], 0x72);
  EXPECT_EQ(p[17], 0x6e);
  EXPECT_EQ(p[21], 0x04);
  EXPECT_EQ(p[22], 1);
  EXPECT_EQ(p[37], 16);
  EXPECT_EQ(p[38], 0x72);
  EXPECT_EQ(p[39], 0x58);
  EXPECT_EQ(p[43], 0x02);
  EXPECT_STREQ(reinterpret_cast<const char*>(&p[44]), "rf test");
  EXPECT_EQ(p[108], 100);  // priority
  EXPECT_EQ(p[111], 42);   // sequence
  EXPECT_EQ(p[113], 0);
  EXPECT_EQ(p[114], 3);
  EXPECT_EQ(p[115], 0x72);
  EXPECT_EQ(p[116], 0x0b);
  EXPECT_EQ(p[117], 0x02);
  EXPECT_EQ(p[118], 0xa1);
  EXPECT_EQ(p[123], 0x02);
  EXPECT_EQ(p[124], 0x01);  // 513 values
  EXPECT_EQ(p[125], 0);     // start code
  EXPECT_EQ(p[126], 7);
  EXPECT_EQ(p[637], 9);
  EXPECT_THROW(e131_packet(u, 0, 0, cid, "x"), std::exception);
}

TEST(Dmx, ArtDmxPacketLayout) {
  Universe u{};
  u[0] = 5;
  const std::vector<uint8_t> p = artdmx_packet(u, 0x0123, 9);
  ASSERT_EQ(p.size(), 530u);
  EXPECT_EQ(std::memcmp(&p[0], "Art-Net\0", 8), 0);
  EXPECT_EQ(p[8], 0x00);
  EXPECT_EQ(p[9], 0x50);
  EXPECT_EQ(p[11], 14);
  EXPECT_EQ(p[12], 9);
  EXPECT_EQ(p[14], 0x23);
  EXPECT_EQ(p[15], 0x01);
  EXPECT_EQ(p[16], 0x02);
  EXPECT_EQ(p[17], 0x00);
  EXPECT_EQ(p[18], 5);
}

TEST(Dmx, Targets) {
  EXPECT_EQ(parse_dmx_target("sim").kind, DmxTarget::sim);
  const DmxTarget s = parse_dmx_target("sacn:10.0.0.5:7");
  EXPECT_EQ(s.kind, DmxTarget::sacn);
  EXPECT_EQ(s.host, "10.0.0.5");
  EXPECT_EQ(s.universe, 7);
  EXPECT_EQ(parse_dmx_target("artnet:host").universe, 0);
  EXPECT_EQ(parse_dmx_target("sacn:host").universe, 1);
  EXPECT_THROW(parse_dmx_target("dmx512"), std::exception);
  EXPECT_EQ(parse_dmx_target("ola").kind, DmxTarget::ola);
  EXPECT_EQ(parse_dmx_target("ola").universe, 1);
  EXPECT_EQ(parse_dmx_target("ola:12").universe, 12);
  EXPECT_THROW(parse_dmx_target("ola:x"), std::exception);
  EXPECT_THROW(parse_dmx_target("sacn:host:7x"), std::exception);
  EXPECT_TRUE(parse_dmx_target("sacn:h").needs_refresh());
  EXPECT_TRUE(parse_dmx_target("artnet:h").needs_refresh());
  EXPECT_FALSE(parse_dmx_target("ola").needs_refresh());
  EXPECT_FALSE(parse_dmx_target("enttec").needs_refresh());
}

// A network link resends the last frame while it lives, each with the next sequence number (an E1.31 receiver
// drops a repeated one), and a send is one more.
TEST(Dmx, NetworkLinkKeepsTheFrameAlive) {
  // Art-Net to 127.0.0.1: the protocol fixes the port (6454), so the test listens there
  const int rx = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in b{};
  b.sin_family = AF_INET, b.sin_addr.s_addr = htonl(INADDR_LOOPBACK), b.sin_port = htons(6454);
  if (bind(rx, reinterpret_cast<sockaddr*>(&b), sizeof b) != 0) {
    close(rx);
    GTEST_SKIP() << "UDP port 6454 is taken on this machine";
  }
  timeval tv{2, 0};
  setsockopt(rx, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  Universe u{};
  u[3] = 77;
  std::vector<int> seq;
  {
    DmxLink link(parse_dmx_target("artnet:127.0.0.1:0"), 250, 0.05);
    link.send(u);
    for (int k = 0; k < 5; ++k) {
      uint8_t p[600];
      const ssize_t n = recv(rx, p, sizeof p, 0);
      ASSERT_EQ(n, 530);
      EXPECT_EQ(p[18 + 3], 77);
      seq.push_back(p[12]);
    }
    link.check();
  }
  close(rx);
  // 251 for the send, then 252, 253, 254, 255 for the resends (uint8_t, counting on from the state's 250)
  EXPECT_EQ(seq, (std::vector<int>{251, 252, 253, 254, 255}));
}

TEST(Dmx, EnttecWidgetReplyBehindTheFtdiStatusBytes) {
  // The reply to Get Widget Parameters, split across two 64-byte USB packets, each led by the FTDI's 2 status
  // bytes (0x31 0x60): the status bytes inside the message must go, or the length and the end byte are off.
  std::vector<uint8_t> usb(64 + 9, 0);
  usb[0] = 0x31, usb[1] = 0x60;
  for (int i = 2; i < 58; ++i) usb[i] = 0x11;  // 56 bytes of something before the reply
  const uint8_t reply[10] = {0x7E, 3, 5, 0, 0x2C, 0x01, 9, 1, 40, 0xE7};
  for (int i = 0; i < 6; ++i) usb[58 + i] = reply[i];
  usb[64] = 0x31, usb[65] = 0x60;
  for (int i = 6; i < 10; ++i) usb[66 + i - 6] = reply[i];
  usb.resize(70);
  const std::vector<uint8_t> p = ftdi_payload(usb.data(), static_cast<int>(usb.size()));
  ASSERT_EQ(p.size(), 56u + 10u);
  const EnttecParams e = enttec_params(p);
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.firmware, 0x012C);
  EXPECT_EQ(e.break_time, 9);
  EXPECT_EQ(e.mab_time, 1);
  EXPECT_EQ(e.rate_hz, 40);
  // the raw bytes, status bytes left in, do not parse: the message is broken by them
  EXPECT_FALSE(enttec_params(std::vector<uint8_t>(usb.begin(), usb.end())).found);
  // incomplete: not found yet; another label: skipped
  EXPECT_FALSE(enttec_params(std::vector<uint8_t>(p.begin(), p.end() - 1)).found);
  EXPECT_FALSE(enttec_params({0x7E, 6, 5, 0, 1, 2, 3, 4, 5, 0xE7}).found);
}

}  // namespace
}  // namespace rf
