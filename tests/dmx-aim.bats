#!/usr/bin/env bats
# dmx-aim from the outside: the calibration's head, pan and tilt in 16-bit DMX, the kernel's iris and frost, the
# settle time from the head's travel, the virtual rig lit as DMX left it, and E1.31 / Art-Net on the wire.
bats_require_minimum_version 1.5.0
load helpers

setup_file() {
  cd "$BATS_FILE_TMPDIR"
  make -s -f "$ROOT/pipelines/calibrate.mk" SESSION=. STEP_DEG=10 PAN_DEG=0,350 TILT_DEG=135,265 SIZE=160 >/dev/null 2>&1
  cp -r "$ROOT/tests/data/fixtures" "$ROOT/tests/data/rig.json" .
}
setup() { cd "$BATS_FILE_TMPDIR"; rm -f rig-state.json; }

@test "dmx-aim: no arguments print usage and exit 2; --help exits 0" {
  run --separate-stderr dmx-aim
  [ "$status" -eq 2 ]
  run dmx-aim --help
  [ "$status" -eq 0 ]
}

@test "dmx-aim sim: the head's channels, the kernel's iris and frost, the others dark, the sequence counting" {
  dmx-aim --theta-deg 40 --phi-deg 30 -o a.json
  head=$(jq -r .head a.json)
  base=$(jq -r --arg h "$head" '.heads[] | select(.name == $h) | .address' rig.json)
  # 16-bit pan over 430 degrees: coarse on the head's first channel, fine on its third
  pan16=$(jq "[.channels[0].value, .channels[2].value] | .[0] * 256 + .[1]" a.json)
  close "$(jq .pan_deg a.json)" "$(jq -n "$pan16 / 65535 * 430")" 1e-9
  jq -e '.channels[5].value == 16 and .channels[6].value == 255 and .channels[7].value == 38 and .channels[14].value == 0' a.json
  [ "$(jq -r '.channels[0].channel' a.json)" -eq "$base" ]
  jq -e --arg h "$head" '[.heads[] | select(.name != $h) | .on] == [false]' rig-state.json
  other=$(jq -r --arg h "$head" '.heads[] | select(.name != $h) | .address' rig.json)
  [ "$(jq ".universe[$other - 1 + 6]" rig-state.json)" -eq 0 ]   # its dimmer
  dmx-aim --theta-deg 40 --phi-deg 30 --kernel wide -o w.json
  jq -e '.channels[7].value == 126 and .channels[14].value == 103 and .frost and .sequence == 2' w.json
}

@test "dmx-aim: the settle time is the slower axis's travel plus the settle" {
  dmx-aim --theta-deg 30 --phi-deg 100 -o a.json
  dmx-aim --theta-deg 60 --phi-deg 250 -o b.json
  if [ "$(jq -r .head a.json)" = "$(jq -r .head b.json)" ]; then
    want=$(jq -n --slurpfile a a.json --slurpfile b b.json \
      '[(($b[0].pan_deg - $a[0].pan_deg) | fabs) / 143, (($b[0].tilt_deg - $a[0].tilt_deg) | fabs) / 135] | max + 0.3')
    close "$(jq .settle_s b.json)" "$want" 1e-9
  fi
  # aiming again where the head already is: only the settle
  dmx-aim --theta-deg 60 --phi-deg 250 -o c.json
  close "$(jq .settle_s c.json)" 0.3 1e-9
}

@test "dmx-aim + hdr-shoot: the virtual rig lights the direction asked for, through its hidden geometry" {
  for dir in "40 30" "15 200" "70 300"; do
    set -- $dir
    dmx-aim --theta-deg "$1" --phi-deg "$2" -o aim.json
    hdr-shoot --camera sim:board --rig rig.json --rig-state rig-state.json --out-dir shot
    # the calibration's error and the 16-bit steps together: within 0.1 degree (the unit test: 0.03 at worst)
    jq -e -n --slurpfile b shot/bracket.json --argjson t "$1" --argjson p "$2" '
      ($b[0].theta_rad) as $bt | ($b[0].phi_rad) as $bp | ($t * 0.017453292519943295) as $rt | ($p * 0.017453292519943295) as $rp
      | (($bt | sin) * ($rt | sin) * (($bp - $rp) | cos) + ($bt | cos) * ($rt | cos)) | acos * 57.29577951308232 < 0.1'
  done
}

@test "dmx-aim sacn / artnet: the frame on the wire carries the universe, and the sequence number counts" {
  command -v python3 >/dev/null || skip "python3 is not installed"
  recv() {  # PORT COUNT OUT: the payloads of COUNT datagrams to 127.0.0.1:PORT, hex, one per line
    python3 -c '
import socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", int(sys.argv[1]))); s.settimeout(20)
open(sys.argv[3] + ".ready", "w").close()
with open(sys.argv[3], "w") as f:
    for _ in range(int(sys.argv[2])): f.write(s.recv(2048).hex() + "\n")' "$@"
  }
  recv 5568 2 sacn.hex & pid=$!
  for _ in $(seq 50); do [ -e sacn.hex.ready ] && break; sleep 0.1; done
  dmx-aim --theta-deg 40 --phi-deg 30 --dmx sacn:127.0.0.1:7 --no-wait -o a.json
  dmx-aim --theta-deg 41 --phi-deg 30 --dmx sacn:127.0.0.1:7 --no-wait -o b.json
  wait $pid
  p=$(sed -n 2p sacn.hex)
  [ ${#p} -eq $((638 * 2)) ]
  [ "${p:8:18}" = "4153432d45312e3137" ]                 # ASC-E1.17
  [ "${p:226:4}" = "0007" ]                              # universe 7
  [ $((16#${p:222:2})) -eq "$(jq .sequence b.json)" ]    # sequence
  # the DMX slots are the rig state's universe
  want=$(jq -r '.universe | map(. as $v | "0123456789abcdef" | .[($v / 16 | floor):($v / 16 | floor) + 1] + .[($v % 16):($v % 16) + 1]) | join("")' rig-state.json)
  [ "${p:252}" = "$want" ]
  recv 6454 1 art.hex & pid=$!
  for _ in $(seq 50); do [ -e art.hex.ready ] && break; sleep 0.1; done
  dmx-aim --theta-deg 40 --phi-deg 30 --dmx artnet:127.0.0.1:3 --no-wait -o c.json
  wait $pid
  a=$(cat art.hex)
  [ "${a:0:16}" = "4172742d4e657400" ] && [ "${a:16:4}" = "0050" ] && [ "${a:28:4}" = "0300" ] && [ "${a:32:4}" = "0200" ]
}

@test "dmx-aim sacn / artnet: OLA's olad receives the universe (a real E1.31 and Art-Net receiver)" {
  [ "$(id -u)" -eq 0 ] || skip "needs root for a network namespace (unshare -n) with a TAP device"
  command -v olad >/dev/null && command -v setpriv >/dev/null || skip "OLA is not installed (scripts/install-deps installs ola)"
  id olad >/dev/null 2>&1 || skip "no user olad (Debian's ola package creates it)"
  unshare -n bash -c 'ip tuntap add dev t0 mode tap' 2>/dev/null || skip "this machine allows no network namespace with a TAP device"
  # OLA universe 1 is E1.31 universe 1 and Art-Net port-address 0:0:1
  for proto in e131:sacn artnet:artnet; do
    rm -f rig-state.json
    got=$(unshare -n "$ROOT/tests/tools/olad-netns" "${proto%%:*}" \
      dmx-aim --theta-deg 40 --phi-deg 30 --dmx "${proto#*:}:10.77.0.1:1" --no-wait -o a.json)
    # what olad holds in universe 1 is what dmx-aim sent: the whole universe of the rig state
    jq -e -n --argjson got "$got" --slurpfile s rig-state.json '$got.dmx == $s[0].universe'
    jq -e -n --argjson got "$got" --slurpfile a a.json '[$a[0].channels[] | .value] as $v | $got.dmx[($a[0].channels[0].channel - 1):($a[0].channels[0].channel - 1 + ($v | length))] == $v'
    # and the universe is not empty (the head's dimmer is open)
    jq -e -n --argjson got "$got" '$got.dmx | add > 255'
  done
}

@test "dmx-aim udmx / enttec: libusb sends exactly the expected transfers to emulated devices (umockdev)" {
  command -v umockdev-run >/dev/null || skip "umockdev is not installed (scripts/install-deps installs it)"
  dmx-aim --theta-deg 40 --phi-deg 30 -o sim.json   # the universe the rig state then holds is what must go out
  mv rig-state.json want.json
  u=$(jq -r '.universe | map(. as $v | [$v / 16 | floor, $v % 16] | map("0123456789abcdef"[.:.+1]) | join("")) | join("")' want.json)
  # uDMX: one vendor control transfer, request 2, wValue 512 channels, wIndex 0, the 512 values
  printf '@DEV /dev/bus/usb/001/002 (usbdevfs)\nUSBDEVFS_REAPURBNDELAY 0 2 0 0 0 520 512 0 4002000200000002%s\n' "$u" > udmx.ioctl
  run --separate-stderr umockdev-run --device "$ROOT/tests/data/usb/udmx.umockdev" --ioctl /dev/bus/usb/001/002=udmx.ioctl -- \
    dmx-aim --theta-deg 40 --phi-deg 30 --dmx udmx --no-wait -o u.json
  [ "$status" -eq 0 ]
  cmp <(jq -c .universe rig-state.json) <(jq -c .universe want.json)
  # Enttec DMX USB Pro: FTDI reset, purge RX, purge TX, latency 2 ms, then 7E 06 01 02 00 <512> E7 on bulk endpoint 2
  rm rig-state.json
  printf '@DEV /dev/bus/usb/001/003 (usbdevfs)\n' > enttec.ioctl
  for setup in 4000000001000000 4000010001000000 4000020001000000 4009020001000000; do
    printf 'USBDEVFS_REAPURBNDELAY 0 2 0 0 0 8 0 0 %s\n' "$setup" >> enttec.ioctl
  done
  # Get Widget Parameters (label 3), and the widget's reply on endpoint 0x81 behind the FTDI's 2 status bytes:
  # firmware 0x012c, break 9, mark-after-break 1, 40 frames/s
  printf 'USBDEVFS_REAPURBNDELAY 0 3 2 0 0 7 7 0 7e0302000000e7\n' >> enttec.ioctl
  printf ' USBDEVFS_REAPURBNDELAY 0 3 129 0 0 64 12 0 01607e0305002c01090128e7\n' >> enttec.ioctl
  printf 'USBDEVFS_REAPURBNDELAY 0 3 2 0 0 518 518 0 7e06010200%se7\n' "$u" >> enttec.ioctl
  run --separate-stderr umockdev-run --device "$ROOT/tests/data/usb/enttec.umockdev" --ioctl /dev/bus/usb/001/003=enttec.ioctl -- \
    dmx-aim --theta-deg 40 --phi-deg 30 --dmx enttec:EN123456 --no-wait -o e.json
  [ "$status" -eq 0 ]
  jq -e '.dmx == "enttec:EN123456"' e.json
  # a frame that differs from the expected one by its last byte is refused, and the rig state is left alone
  rm rig-state.json
  sed '$ s/e7$/e6/' enttec.ioctl > wrong.ioctl
  run --separate-stderr umockdev-run --device "$ROOT/tests/data/usb/enttec.umockdev" --ioctl /dev/bus/usb/001/003=wrong.ioctl -- \
    dmx-aim --theta-deg 40 --phi-deg 30 --dmx enttec --no-wait -o x.json
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"dmx-aim: enttec: the frame did not go out: LIBUSB_ERROR_IO"* ]]
  [ ! -e rig-state.json ] && [ ! -e x.json ]
  # an FTDI cable under the Enttec name that never answers the widget query (an Open DMX USB: only the FTDI's
  # status bytes come back): refused before anything goes on the DMX line
  grep -v '^USBDEVFS_REAPURBNDELAY 0 3 2 0 0 518 ' enttec.ioctl | sed 's/^ USBDEVFS_REAPURBNDELAY 0 3 129 0 0 64 12 0 .*/ USBDEVFS_REAPURBNDELAY 0 3 129 0 0 64 2 0 0160/' > silent.ioctl
  run --separate-stderr umockdev-run --device "$ROOT/tests/data/usb/enttec.umockdev" --ioctl /dev/bus/usb/001/003=silent.ioctl -- \
    dmx-aim --theta-deg 40 --phi-deg 30 --dmx enttec --no-wait -o x.json
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"dmx-aim: enttec: the device does not answer as a DMX USB Pro (no reply to Get Widget Parameters)"* ]]
  [ ! -e rig-state.json ] && [ ! -e x.json ]
  # no such device: one line that says what to check
  run --separate-stderr umockdev-run --device "$ROOT/tests/data/usb/udmx.umockdev" -- \
    dmx-aim --theta-deg 40 --phi-deg 30 --dmx enttec:EN123456 --no-wait -o x.json
  [ "$status" -ne 0 ]
  [[ "$stderr" == *'dmx-aim: enttec:EN123456: no Enttec DMX USB Pro (0403:6001, "ENTTEC" / "DMX USB PRO") with serial EN123456 on the USB bus: is it plugged in?'* ]]
}

@test "dmx-aim: what cannot be done is one line, and the rig state stays as it was" {
  dmx-aim --theta-deg 40 -o a.json
  cp rig-state.json before.json
  run --separate-stderr dmx-aim --theta-deg 120 -o x.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == "dmx-aim: calibration.json: no head reaches theta 120."* ]]
  run --separate-stderr dmx-aim --theta-deg 40 --kernel "$ROOT/tests/data/kernel-spot.json" -o x.json
  [ "$status" -eq 1 ]
  assert_one_line_error dmx-aim "$ROOT/tests/data/kernel-spot.json" "iris_percent"
  jq '.heads[1].address = 10' rig.json > overlap.json
  run --separate-stderr dmx-aim --rig overlap.json --theta-deg 40 -o x.json
  [ "$status" -eq 1 ]
  assert_one_line_error dmx-aim overlap.json "share DMX channels"
  run --separate-stderr dmx-aim --theta-deg 40 --dmx dmx512 -o x.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *'"dmx512" is not sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE], udmx or enttec[:SERIAL]'* ]]
  cmp rig-state.json before.json
  [ ! -e x.json ]
}
