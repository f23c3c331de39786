// Performance report (not a timed test): the haptic loop's tick latency p99 with no client, then with four
// WebSocket clients each receiving the 60 Hz state stream and one of them sending setpoints at 60 Hz. The
// loop thread never touches the network, so the two should agree within noise (goal: within 10 %).
// usage: viewer_load_report [seconds per run, default 5]
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "protocol.hpp"
#include "viewer_server.hpp"
#include "viewer_session.hpp"

namespace {

using namespace robossis::viewer;
namespace beast = boost::beast;
using tcp = boost::asio::ip::tcp;

struct Run {
  double p50 = 0, p99 = 0, rate = 0;
  long states = 0;
};

Run measure(int clients, double seconds) {
  SessionOptions so;
  so.fracture = false;
  ViewerSession session(so);
  ServerOptions opt;
  opt.port = 0;
  ViewerServer server(session, opt);
  std::thread io([&] { server.run(); });
  std::atomic<bool> stop{false};
  std::atomic<long> states{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      boost::asio::io_context ioc;
      beast::websocket::stream<tcp::socket> ws(ioc);
      tcp::resolver resolver(ioc);
      boost::asio::connect(ws.next_layer(), resolver.resolve("127.0.0.1", std::to_string(server.port())));
      ws.handshake("127.0.0.1", "/ws");
      ws.write(boost::asio::buffer(encode(ClientMessage{HelloMessage{c == 0, "load"}})));
      std::uint64_t seq = 0;
      while (!stop.load()) {
        beast::flat_buffer b;
        ws.read(b);
        ++states;
        if (c == 0) {  // one setpoint per state received: 60 Hz
          SetpointMessage m;
          m.sequence = ++seq;
          m.position_D = {0.002 * std::sin(0.05 * static_cast<double>(seq)), 0.0, 0.0};
          ws.write(boost::asio::buffer(encode(ClientMessage{m})));
        }
      }
      beast::error_code ec;
      ws.close(beast::websocket::close_code::normal, ec);
    });
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(0.5));
  const std::string restart = session.reenable();  // restarts the runner: statistics from here
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  StateMessage s;
  session.fill_state(s);
  stop.store(true);
  for (auto& t : threads) t.join();
  server.stop();
  io.join();
  Run r;
  r.p50 = s.latency_p50;
  r.p99 = s.latency_p99;
  r.rate = s.achieved_rate;
  r.states = states.load();
  if (!restart.empty()) std::fprintf(stderr, "viewer_load_report: reenable: %s\n", restart.c_str());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  if (!(seconds > 0)) {
    std::fprintf(stderr, "usage: viewer_load_report [seconds > 0]\n");
    return 2;
  }
  const Run none = measure(0, seconds);
  const Run four = measure(4, seconds);
  std::printf("viewer load report (%.1f s per run, 1 kHz loop)\n", seconds);
  std::printf("  no client   tick p50 %.2f us, p99 %.2f us, rate %.1f Hz\n", 1e6 * none.p50, 1e6 * none.p99, none.rate);
  std::printf("  4 clients   tick p50 %.2f us, p99 %.2f us, rate %.1f Hz (%ld state messages received)\n",
              1e6 * four.p50, 1e6 * four.p99, four.rate, four.states);
  std::printf("  p99 ratio   %.3f (goal <= 1.10)\n", four.p99 / none.p99);
  return 0;
}
