/// femservo_relay: forwards typed channels from one LCM URL to another,
/// checking each message and optionally dropping or delaying it — a
/// fault-injecting link for tests, or a bridge between two LCM networks.
#include <deque>
#include <mutex>
#include <random>

#include "femservo/heartbeat_t.hpp"
#include "procs/relay/relay_config.h"
#include "procs/runtime/channels.h"
#include "procs/runtime/fixed_rate_loop.h"
#include "procs/runtime/process_main.h"

namespace femservo {
namespace {

struct Pending {
  double release;  // monotonic s
  std::string channel;
  std::vector<uint8_t> data;
};

int DoMain(ProcessContext& ctx) {
  const RelayConfig cfg = LoadConfig<RelayConfig>(ctx.args.config_path);
  CheckConfig(cfg.output_url != ctx.node.url(), "output_url", "must differ from the input URL " + ctx.node.url());
  ProcessHealth out_health;
  LcmNode out(cfg.output_url, out_health);
  std::mt19937 rng(static_cast<uint32_t>(cfg.seed));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::mutex mutex;
  std::deque<Pending> queue;

  for (const std::string& name : cfg.channels) {
    const wire::TypeSchema* type = wire::FindType(channels::FindChannel(name)->type);
    ctx.node.SubscribeChecked(name, *type, [&](const lcm::ReceiveBuffer& rbuf, const std::string& channel) {
      std::lock_guard<std::mutex> lock(mutex);
      if (uniform(rng) < cfg.drop_probability) {
        ctx.health.dropped.fetch_add(1);
        return;
      }
      const uint8_t* p = static_cast<const uint8_t*>(rbuf.data);
      queue.push_back({MonotonicSeconds() + cfg.delay, channel, std::vector<uint8_t>(p, p + rbuf.data_size)});
    });
  }
  const LcmNode::ReceiveScope receiving = ctx.node.StartReceiving();  // stopped before the handlers' state dies
  ctx.heartbeat.Start();
  ctx.health.state.store(heartbeat_t::STATE_RUNNING);

  WallClock wall;  // the link's delay is real time, whatever the system clock
  FixedRateLoop loop(wall, 0.001, ctx.stop);
  const HeartbeatPublisher::Reporting reporting = ctx.heartbeat.Report(loop.stats());  // cleared before the loop goes
  std::vector<Pending> due;
  loop.Run([&](int64_t, double) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      const double now = MonotonicSeconds();
      while (!queue.empty() && queue.front().release <= now) {
        due.push_back(std::move(queue.front()));
        queue.pop_front();
      }
    }
    for (const Pending& p : due) {
      if (out.PublishRaw(p.channel, p.data.data(), p.data.size())) ctx.health.published.fetch_add(1);
    }
    due.clear();
  });
  return 0;
}

}  // namespace
}  // namespace femservo

int main(int argc, char** argv) { return femservo::RunProcess(argc, argv, "relay", nullptr, femservo::DoMain); }
