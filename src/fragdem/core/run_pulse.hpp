// A heartbeat from the long loops that run before a run's first step: a bonded specimen's
// compaction and relaxation take up to 25 minutes at the seed's size.  Each loop calls
// pulse() with its phase, how far it is (0-1, or < 0 when it cannot tell) and its steps; the run
// driver installs a handler that moves the progress line and keeps run.json's heartbeat
// fresh.  Without a handler a pulse does nothing, so the genesis stays free of I/O.
#pragma once

namespace fragdem {

using PulseHandler = void (*)(void* context, const char* phase, double fraction, long long steps);

struct PulseSink {
  PulseHandler handler = nullptr;
  void* context = nullptr;
};
inline PulseSink g_pulse_sink;

inline void set_pulse_handler(PulseHandler handler, void* context) {
  g_pulse_sink = {handler, context};
}

inline void pulse(const char* phase, double fraction, long long steps) {
  if (g_pulse_sink.handler) g_pulse_sink.handler(g_pulse_sink.context, phase, fraction, steps);
}

}  // namespace fragdem
