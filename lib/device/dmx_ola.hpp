// DMX through OLA's olad (DMX=ola[:UNIVERSE]): the universe goes to olad over its client protocol (localhost:9010),
// and olad sends it on to every output patched to the universe (E1.31, Art-Net, the USB widgets it drives),
// refreshing each as its protocol needs, for as long as olad runs: the frame outlives the process that sent it.
// Connecting checks that olad runs and that the universe has an output port patched (else the heads would never
// see a frame); every send waits until olad has accepted it.
#pragma once
#include <memory>

#include "device/dmx.hpp"

namespace rf {

std::unique_ptr<OlaConnection, OlaClose> ola_connect(int universe);
void ola_send(OlaConnection& c, const Universe& u);

}  // namespace rf
