#include "device/dmx_ola.hpp"

#include <ola/Callback.h>
#include <ola/DmxBuffer.h>
#include <ola/Logging.h>
#include <ola/client/ClientWrapper.h>
#include <ola/client/OlaClient.h>

#include <string>

#include "core/error.hpp"

namespace rf {

struct OlaConnection {
  ola::client::OlaClientWrapper wrapper{false};  // never starts an olad of its own
  int universe = 1;
  std::string spec() const { return "ola:" + std::to_string(universe); }
  // Runs olad's replies until one stops the select server, or 5 s pass.
  void wait() {
    ola::io::SelectServer* ss = wrapper.GetSelectServer();
    const ola::thread::timeout_id t =
        ss->RegisterSingleTimeout(5000, ola::NewSingleCallback(ss, &ola::io::SelectServer::Terminate));
    ss->Run();
    ss->RemoveTimeout(t);
  }
};

namespace {
// olad's answer to one request; it stops the select server
struct Reply {
  explicit Reply(ola::io::SelectServer* s) : ss(s) {}
  ola::io::SelectServer* ss;
  bool done = false;
  std::string error;
  unsigned outputs = 0;
  void info(const ola::client::Result& r, const ola::client::OlaUniverse& u) {
    if (!r.Success())
      error = r.Error();
    else
      outputs = u.OutputPortCount();
    done = true;
    ss->Terminate();
  }
  void sent(const ola::client::Result& r) {
    if (!r.Success()) error = r.Error();
    done = true;
    ss->Terminate();
  }
};
constexpr const char* kStart =
    "start it (systemctl start olad, or olad -l 2 as a user), or choose another DMX back end";
}  // namespace

void OlaClose::operator()(OlaConnection* c) const { delete c; }

std::unique_ptr<OlaConnection, OlaClose> ola_connect(int universe) {
  ola::InitLogging(ola::OLA_LOG_NONE, ola::OLA_LOG_STDERR);
  std::unique_ptr<OlaConnection, OlaClose> c(new OlaConnection);
  c->universe = universe;
  if (!c->wrapper.Setup())
    throw Error(c->spec(), "", std::string("olad is not running (nothing answers on localhost:9010): ") + kStart);
  Reply reply{c->wrapper.GetSelectServer()};
  c->wrapper.GetClient()->FetchUniverseInfo(universe, ola::NewSingleCallback(&reply, &Reply::info));
  c->wait();
  if (!reply.done) throw Error(c->spec(), "", "olad does not answer");
  if (!reply.error.empty() || reply.outputs == 0)
    throw Error(c->spec(), "",
                "olad has no output port patched to universe " + std::to_string(universe) +
                    (reply.error.empty() ? "" : " (" + reply.error + ")") +
                    ": the heads would see no frame; patch an output to it (ola_patch -d DEVICE -p PORT -u " +
                    std::to_string(universe) + ", or olad's web page on port 9090)");
  return c;
}

void ola_send(OlaConnection& c, const Universe& u) {
  ola::DmxBuffer buf(u.data(), static_cast<unsigned>(u.size()));
  Reply reply{c.wrapper.GetSelectServer()};
  c.wrapper.GetClient()->SendDMX(c.universe, buf,
                                 ola::client::SendDMXArgs(ola::NewSingleCallback(&reply, &Reply::sent)));
  c.wait();
  if (!reply.done) throw Error(c.spec(), "", std::string("olad did not take the frame (it stopped?): ") + kStart);
  if (!reply.error.empty()) throw Error(c.spec(), "", "olad refused the frame: " + reply.error);
}

}  // namespace rf
