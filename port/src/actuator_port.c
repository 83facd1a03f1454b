/* The actuator port's adapter (include/chutedyn/port/actuator_port.h). */
#include "chutedyn/port/actuator_port.h"

#include <math.h>
#include <string.h>

static int finite_f(float x) {
  return isfinite(x) ? 1 : 0;
}

static float clamp_unit(float x) {
  return x < -1.0f ? -1.0f : (x > 1.0f ? 1.0f : x);
}

chutedyn_actuator_config chutedyn_actuator_config_defaults(uint32_t channels, float step_s) {
  chutedyn_actuator_config c;
  memset(&c, 0, sizeof c);
  c.channels = channels;
  c.step_s = step_s;
  c.stale_timeout_s = 0.5f;
  c.fallback = CHUTEDYN_ACTUATOR_FALLBACK_HOLD;
  c.max_rate_per_s = 0.0f;
  return c;
}

static chutedyn_status check_config(const chutedyn_actuator_config* c) {
  uint32_t i;
  if (c->channels < 1u || c->channels > CHUTEDYN_ACTUATOR_MAX_CHANNELS)
    return CHUTEDYN_STATUS_ACTUATOR_CHANNELS_INVALID;
  if (!finite_f(c->step_s) || !(c->step_s > 0.0f) || !finite_f(c->stale_timeout_s) ||
      !(c->stale_timeout_s > 0.0f))
    return CHUTEDYN_STATUS_ACTUATOR_TIMING_INVALID;
  if (c->fallback != CHUTEDYN_ACTUATOR_FALLBACK_HOLD &&
      c->fallback != CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL)
    return CHUTEDYN_STATUS_ACTUATOR_FALLBACK_INVALID;
  if (!finite_f(c->max_rate_per_s) || !(c->max_rate_per_s >= 0.0f))
    return CHUTEDYN_STATUS_ACTUATOR_RATE_INVALID;
  for (i = 0; i < CHUTEDYN_ACTUATOR_MAX_CHANNELS; ++i)
    if (!(c->initial_command[i] >= -1.0f && c->initial_command[i] <= 1.0f))
      return CHUTEDYN_STATUS_CONTROL_POSITION_INVALID;
  return CHUTEDYN_STATUS_OK;
}

static void start(chutedyn_actuator_adapter* a) {
  uint32_t i;
  memset(&a->track, 0, sizeof a->track);
  for (i = 0; i < CHUTEDYN_ACTUATOR_MAX_CHANNELS; ++i)
    a->track.wanted[i] = a->track.output[i] = a->config.initial_command[i];
  a->trial = a->track;
  a->in_step = 0u;
}

chutedyn_status chutedyn_actuator_adapter_init(chutedyn_actuator_adapter* adapter,
                                               const chutedyn_actuator_hook* hook,
                                               const chutedyn_actuator_config* config) {
  chutedyn_status s;
  double steps;
  uint32_t i;
  if (adapter == NULL || hook == NULL || config == NULL) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  adapter->initialised = 0u;
  if (hook->read == NULL) return CHUTEDYN_STATUS_ACTUATOR_MISSING_READ;
  s = check_config(config);
  if (s != CHUTEDYN_STATUS_OK) return s;
  adapter->hook = *hook;
  adapter->config = *config;
  /* Stale when more than timeout / step steps have passed without a new
   * set (in double: 0.5 / 0.01f is 50.0000001, not 49.99...; a tiny
   * margin keeps a whole number of steps whole). */
  steps = (double)config->stale_timeout_s / (double)config->step_s;
  adapter->stale_steps = steps >= 1.8e19 ? UINT64_MAX : (uint64_t)(steps * (1.0 + 1e-9));
  adapter->max_step = config->max_rate_per_s * config->step_s;
  if (config->max_rate_per_s > 0.0f && !(adapter->max_step > 0.0f))
    return CHUTEDYN_STATUS_ACTUATOR_RATE_INVALID; /* a limit that rounds to no motion */
  for (i = 0; i < CHUTEDYN_ACTUATOR_MAX_CHANNELS; ++i) {
    adapter->fault[i].kind = CHUTEDYN_ACTUATOR_FAULT_NONE;
    adapter->fault[i].value = 0.0f;
  }
  start(adapter);
  adapter->initialised = 1u;
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_actuator_adapter_reset(chutedyn_actuator_adapter* adapter) {
  if (adapter == NULL) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  if (adapter->initialised != 1u) return CHUTEDYN_STATUS_NOT_INITIALISED;
  if (adapter->hook.reset != NULL) adapter->hook.reset(adapter->hook.context);
  start(adapter);
  return CHUTEDYN_STATUS_OK;
}

chutedyn_status chutedyn_actuator_adapter_set_fault(chutedyn_actuator_adapter* adapter,
                                                    uint32_t channel,
                                                    const chutedyn_actuator_fault* fault) {
  if (adapter == NULL || fault == NULL) return CHUTEDYN_STATUS_NULL_ARGUMENT;
  if (adapter->initialised != 1u) return CHUTEDYN_STATUS_NOT_INITIALISED;
  if (channel >= adapter->config.channels) return CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID;
  switch (fault->kind) {
    case CHUTEDYN_ACTUATOR_FAULT_NONE:
    case CHUTEDYN_ACTUATOR_FAULT_REVERSED:
      break;
    case CHUTEDYN_ACTUATOR_FAULT_STUCK:
      if (!(fault->value >= -1.0f && fault->value <= 1.0f))
        return CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID;
      break;
    case CHUTEDYN_ACTUATOR_FAULT_OFFSET:
      if (!finite_f(fault->value)) return CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID;
      break;
    default:
      return CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID;
  }
  adapter->fault[channel] = *fault;
  return CHUTEDYN_STATUS_OK;
}

/* Steps 1 and 2 of the header: reads the hook, takes a new set in. */
static uint32_t read_commands(chutedyn_actuator_adapter* a, uint64_t now_us) {
  chutedyn_actuator_track* w = &a->trial;
  chutedyn_actuator_commands c;
  chutedyn_actuator_read_result r;
  uint32_t flags = 0u, i;
  memset(&c, 0, sizeof c);
  r = a->hook.read(a->hook.context, now_us, &c);
  if (r != CHUTEDYN_ACTUATOR_READ_OK ||
      (w->have_command != 0u && c.timestamp_us < w->last_timestamp_us)) {
    return CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND;
  }
  if (w->have_command != 0u && c.timestamp_us == w->last_timestamp_us) return 0u; /* a repeat */
  w->have_command = 1u;
  w->last_timestamp_us = c.timestamp_us;
  w->last_new_step = w->step;
  ++w->health.new_commands;
  for (i = 0; i < a->config.channels; ++i) {
    const float x = c.command[i];
    if (!finite_f(x)) {
      flags |= CHUTEDYN_ACTUATOR_FLAG_NOT_FINITE;
    } else {
      if (x < -1.0f || x > 1.0f) flags |= CHUTEDYN_ACTUATOR_FLAG_OUT_OF_RANGE;
      w->wanted[i] = clamp_unit(x);
    }
  }
  return flags;
}

static float with_fault(const chutedyn_actuator_fault* f, float x) {
  switch (f->kind) {
    case CHUTEDYN_ACTUATOR_FAULT_STUCK:
      return f->value;
    case CHUTEDYN_ACTUATOR_FAULT_REVERSED:
      return -x;
    case CHUTEDYN_ACTUATOR_FAULT_OFFSET:
      return clamp_unit(x + f->value);
    default:
      return x;
  }
}

static void count(chutedyn_actuator_health* h, uint32_t flags) {
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND) != 0u) ++h->no_command;
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_NOT_FINITE) != 0u) ++h->not_finite;
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_OUT_OF_RANGE) != 0u) ++h->out_of_range;
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED) != 0u) ++h->rate_limited;
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_STALE) != 0u) ++h->stale;
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_FALLBACK) != 0u) ++h->fallback;
  if ((flags & CHUTEDYN_ACTUATOR_FLAG_FAULT_INJECTED) != 0u) ++h->fault_injected;
}

uint32_t chutedyn_actuator_adapter_begin_step(chutedyn_actuator_adapter* adapter, uint64_t now_us,
                                              uint32_t count_in, float* commands) {
  chutedyn_actuator_track* w;
  uint32_t flags, i, n;
  int stale;
  if (adapter == NULL || adapter->initialised != 1u || adapter->in_step != 0u)
    return CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND;
  adapter->trial = adapter->track;
  adapter->in_step = 1u;
  w = &adapter->trial;
  flags = read_commands(adapter, now_us);
  stale = w->step - w->last_new_step > adapter->stale_steps;
  if (stale) flags |= CHUTEDYN_ACTUATOR_FLAG_STALE | CHUTEDYN_ACTUATOR_FLAG_FALLBACK;
  n = commands == NULL
          ? 0u
          : (count_in < adapter->config.channels ? count_in : adapter->config.channels);
  for (i = 0; i < adapter->config.channels; ++i) {
    float target = w->wanted[i];
    float out;
    if (stale && adapter->config.fallback == CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL) target = 0.0f;
    out = target;
    if (adapter->max_step > 0.0f) {
      const float d = target - w->output[i];
      if (d > adapter->max_step) {
        out = w->output[i] + adapter->max_step;
        flags |= CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED;
      } else if (d < -adapter->max_step) {
        out = w->output[i] - adapter->max_step;
        flags |= CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED;
      }
    }
    w->output[i] = out;
    if (adapter->fault[i].kind != CHUTEDYN_ACTUATOR_FAULT_NONE)
      flags |= CHUTEDYN_ACTUATOR_FLAG_FAULT_INJECTED;
    if (i < n) commands[i] = with_fault(&adapter->fault[i], out);
  }
  count(&w->health, flags);
  if (w->step < UINT64_MAX) ++w->step;
  return flags;
}

void chutedyn_actuator_adapter_end_step(chutedyn_actuator_adapter* adapter, int kept) {
  if (adapter == NULL || adapter->in_step == 0u) return;
  if (kept != 0) adapter->track = adapter->trial;
  adapter->in_step = 0u;
}

static uint32_t source_begin(void* context, uint64_t now_us, uint32_t n, float* commands) {
  return chutedyn_actuator_adapter_begin_step((chutedyn_actuator_adapter*)context, now_us, n,
                                              commands);
}

static void source_end(void* context, int kept) {
  chutedyn_actuator_adapter_end_step((chutedyn_actuator_adapter*)context, kept);
}

chutedyn_command_source chutedyn_actuator_adapter_source(chutedyn_actuator_adapter* adapter) {
  chutedyn_command_source s;
  s.context = adapter;
  s.begin_step = source_begin;
  s.end_step = source_end;
  return s;
}
