#include "device/dmx_usb.hpp"

#include <libusb-1.0/libusb.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>

#include "core/error.hpp"

namespace rf {

std::vector<uint8_t> enttec_packet(const Universe& u) {
  std::vector<uint8_t> p(5 + 512 + 1);
  p[0] = 0x7E, p[1] = 6, p[2] = 513 & 0xff, p[3] = 513 >> 8, p[4] = 0;  // label 6, length 513: start code + slots
  std::copy(u.begin(), u.end(), p.begin() + 5);
  p.back() = 0xE7;
  return p;
}

std::vector<uint8_t> ftdi_payload(const uint8_t* data, int length) {
  std::vector<uint8_t> p;
  for (int packet = 0; packet < length; packet += 64)
    for (int i = packet + 2; i < std::min(length, packet + 64); ++i) p.push_back(data[i]);
  return p;
}

EnttecParams enttec_params(const std::vector<uint8_t>& p) {
  EnttecParams r;
  for (size_t i = 0; i + 4 < p.size(); ++i) {
    if (p[i] != 0x7E || p[i + 1] != 3) continue;
    const size_t len = p[i + 2] | (p[i + 3] << 8);
    if (len < 5 || i + 4 + len >= p.size()) return r;  // not all there yet
    if (p[i + 4 + len] != 0xE7) continue;
    const uint8_t* d = &p[i + 4];
    r.found = true, r.firmware = d[0] | (d[1] << 8), r.break_time = d[2], r.mab_time = d[3], r.rate_hz = d[4];
    return r;
  }
  return r;
}

namespace {

struct Usb {
  libusb_context* ctx = nullptr;
  libusb_device_handle* handle = nullptr;
  std::string what;
  Usb(const std::string& w) : what(w) {
    if (libusb_init(&ctx) != 0) throw Error(what, "", "cannot start libusb");
  }
  ~Usb() {
    if (handle) libusb_close(handle);
    libusb_exit(ctx);
  }
  [[noreturn]] void fail(int rc, const std::string& doing) const {
    std::string hint;
    if (rc == LIBUSB_ERROR_ACCESS) hint = " (no permission: add a udev rule for the device, or run as root)";
    if (rc == LIBUSB_ERROR_NO_DEVICE) hint = " (unplugged? plug it in and run the step again)";
    throw Error(what, "", doing + ": " + libusb_error_name(rc) + hint);
  }
};

// The sysfs string attribute of a USB device ("" if it has none).
std::string sysfs_attr(libusb_device* d, const char* name) {
  char path[256];
  uint8_t ports[8];
  const int n = libusb_get_port_numbers(d, ports, 8);
  std::string dev = std::to_string(libusb_get_bus_number(d)) + "-";
  for (int i = 0; i < n; ++i) dev += (i ? "." : "") + std::to_string(ports[i]);
  std::snprintf(path, sizeof path, "/sys/bus/usb/devices/%s/%s", dev.c_str(), name);
  std::ifstream f(path);
  std::string s;
  std::getline(f, s);
  return s;
}

// Opens the first device with vid:pid that `accept` takes; throws when there is none.
void open_first(Usb& usb, uint16_t vid, uint16_t pid, const std::function<bool(libusb_device*)>& accept,
                const std::string& none) {
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(usb.ctx, &list);
  int rc = LIBUSB_ERROR_NOT_FOUND;
  for (ssize_t i = 0; i < n && !usb.handle; ++i) {
    libusb_device_descriptor d;
    if (libusb_get_device_descriptor(list[i], &d) != 0 || d.idVendor != vid || d.idProduct != pid || !accept(list[i]))
      continue;
    rc = libusb_open(list[i], &usb.handle);
  }
  libusb_free_device_list(list, 1);
  if (!usb.handle) {
    if (rc == LIBUSB_ERROR_NOT_FOUND) throw Error(usb.what, "", none);
    usb.fail(rc, "cannot open the device");
  }
}

int retry(const std::function<int()>& fn) {
  int rc = fn();
  for (int k = 0; k < 2 && (rc == LIBUSB_ERROR_TIMEOUT || rc == LIBUSB_ERROR_PIPE); ++k) rc = fn();
  return rc;
}

}  // namespace

void send_udmx(const Universe& u) {
  Usb usb("udmx");
  open_first(
      usb, 0x16c0, 0x05dc, [](libusb_device*) { return true; },
      "no uDMX (16c0:05dc) on the USB bus: is it plugged in?");
  std::vector<uint8_t> data(u.begin(), u.end());
  const int rc = retry([&] {
    return libusb_control_transfer(usb.handle,
                                   LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_DEVICE | LIBUSB_ENDPOINT_OUT, 2, 512,
                                   0, data.data(), 512, 1000);
  });
  if (rc != 512) usb.fail(rc < 0 ? rc : LIBUSB_ERROR_IO, "the frame did not go out");
}

void send_enttec(const Universe& u, const std::string& serial) {
  Usb usb("enttec" + (serial.empty() ? "" : ":" + serial));
  open_first(
      usb, 0x0403, 0x6001,
      [&](libusb_device* d) {
        const std::string m = sysfs_attr(d, "manufacturer"), p = sysfs_attr(d, "product"), s = sysfs_attr(d, "serial");
        const bool enttec = m.find("ENTTEC") != std::string::npos || p.find("DMX USB PRO") != std::string::npos;
        return enttec && (serial.empty() || s == serial);
      },
      "no Enttec DMX USB Pro (0403:6001, \"ENTTEC\" / \"DMX USB PRO\")" +
          std::string(serial.empty() ? "" : " with serial " + serial) + " on the USB bus: is it plugged in?");
  if (libusb_kernel_driver_active(usb.handle, 0) == 1) libusb_detach_kernel_driver(usb.handle, 0);
  int rc = libusb_claim_interface(usb.handle, 0);
  if (rc != 0) usb.fail(rc, "cannot claim the interface");
  // FTDI vendor requests: reset (0), purge RX and TX (reset 1 and 2), latency timer 2 ms (9)
  const uint8_t out = LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_DEVICE | LIBUSB_ENDPOINT_OUT;
  for (const auto& [req, val] : std::vector<std::pair<uint8_t, uint16_t>>{{0, 0}, {0, 1}, {0, 2}, {9, 2}}) {
    rc = retry(
        [&, req = req, val = val] { return libusb_control_transfer(usb.handle, out, req, val, 1, nullptr, 0, 1000); });
    if (rc < 0) usb.fail(rc, "the FTDI set-up was refused");
  }
  // Get Widget Parameters (no user configuration bytes), and its reply within half a second
  std::vector<uint8_t> ask{0x7E, 3, 2, 0, 0, 0, 0xE7};
  int sent = 0;
  rc = retry(
      [&] { return libusb_bulk_transfer(usb.handle, 0x02, ask.data(), static_cast<int>(ask.size()), &sent, 1000); });
  if (rc != 0) usb.fail(rc, "the widget query did not go out");
  std::vector<uint8_t> reply;
  EnttecParams params;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (!params.found && std::chrono::steady_clock::now() < until) {
    uint8_t buf[64];
    int got = 0;
    if (libusb_bulk_transfer(usb.handle, 0x81, buf, sizeof buf, &got, 100) != 0 && got == 0) break;
    const std::vector<uint8_t> data = ftdi_payload(buf, got);
    reply.insert(reply.end(), data.begin(), data.end());
    params = enttec_params(reply);
  }
  if (!params.found)
    throw Error(usb.what, "",
                "the device does not answer as a DMX USB Pro (no reply to Get Widget Parameters): an Open DMX "
                "USB or another FTDI cable is not supported");
  std::vector<uint8_t> p = enttec_packet(u);
  rc = retry([&] { return libusb_bulk_transfer(usb.handle, 0x02, p.data(), static_cast<int>(p.size()), &sent, 1000); });
  if (rc != 0 || sent != static_cast<int>(p.size()))
    usb.fail(rc != 0 ? rc : LIBUSB_ERROR_IO, "the frame did not go out");
  libusb_release_interface(usb.handle, 0);
}

}  // namespace rf
