/* The actuator port: how flight software hands the simulator its commands,
 * from C or C++, and the adapter that checks them (port/README.md).
 *
 * Flight software fills a chutedyn_actuator_hook (a context pointer and a
 * read function, as the wind sensor's hook). The adapter, a
 * chutedyn_actuator_adapter in the caller's storage, reads it once at the
 * start of every step, checks what it gets, and hands the simulator the
 * commands to use, through chutedyn_actuator_adapter_source() (a
 * chutedyn_command_source for chutedyn_step_commanded(), or for
 * Simulator::step() in C++ through sim/command_source.hpp). Per step, on a
 * copy of its state that only a step that succeeds keeps:
 *
 *   1. read(). NO_DATA, ERROR (or any other value) or a timestamp older
 *      than the last: CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND, nothing new. The
 *      same timestamp: a repeat, nothing new (not a fault).
 *   2. A new set of commands, per channel: NaN or infinity: the last valid
 *      command of that channel holds (FLAG_NOT_FINITE); outside [-1, 1]:
 *      clamped (FLAG_OUT_OF_RANGE). What passes is the channel's wanted
 *      command. Before the first, the wanted commands are the config's
 *      initial ones.
 *   3. No new set for longer than stale_timeout_s (counted in steps, from
 *      the last new set or from the start): FLAG_STALE and FLAG_FALLBACK,
 *      and the wanted command is the fallback's: the last valid one (hold)
 *      or 0 (neutral), chosen at init. A new set takes over at once.
 *   4. Rate limit: each channel's command moves by at most
 *      max_rate_per_s * step_s per step toward the wanted one
 *      (FLAG_RATE_LIMITED when it is held back); 0: no limit.
 *   5. Fault injection (tests): a channel stuck at a position, reversed,
 *      or offset (then clamped), applied to what the simulator gets, not
 *      to the limiter's memory, so clearing the fault resumes at once
 *      (FLAG_FAULT_INJECTED while any is set).
 *
 * None of the bits fails a step; the simulator never receives a NaN or a
 * command outside [-1, 1] from the adapter. Units: commands are actuator
 * positions in [-1, 1]; times in seconds, timestamps in microseconds on the
 * simulation's clock (now_us, the step's start). C99, no heap, no globals.
 */
#ifndef CHUTEDYN_PORT_ACTUATOR_PORT_H
#define CHUTEDYN_PORT_ACTUATOR_PORT_H

#include <stdint.h>

#include "chutedyn/c_api.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CHUTEDYN_ACTUATOR_MAX_CHANNELS 8u

/* The port's bits of a step's flags (bits 25..31; port/flags.hpp names them
 * for C++ as chutedyn::port::actuator_flag). */
#define CHUTEDYN_ACTUATOR_FLAG_NO_COMMAND (1u << 25)     /* read() had nothing new to give */
#define CHUTEDYN_ACTUATOR_FLAG_NOT_FINITE (1u << 26)     /* a NaN or infinite command: held */
#define CHUTEDYN_ACTUATOR_FLAG_OUT_OF_RANGE (1u << 27)   /* a command outside [-1, 1]: clamped */
#define CHUTEDYN_ACTUATOR_FLAG_RATE_LIMITED (1u << 28)   /* a command held back by the rate limit */
#define CHUTEDYN_ACTUATOR_FLAG_STALE (1u << 29)          /* no new command for too long */
#define CHUTEDYN_ACTUATOR_FLAG_FALLBACK (1u << 30)       /* the fallback's commands are in effect */
#define CHUTEDYN_ACTUATOR_FLAG_FAULT_INJECTED (1u << 31) /* a test fault is set on a channel */

typedef struct chutedyn_actuator_commands {
  uint64_t timestamp_us; /* when flight software issued them: a new set, a new timestamp */
  float command[CHUTEDYN_ACTUATOR_MAX_CHANNELS]; /* per channel, in [-1, 1] */
} chutedyn_actuator_commands;

typedef enum chutedyn_actuator_read_result {
  CHUTEDYN_ACTUATOR_READ_OK = 0,      /* *out written: the latest set (may be a repeat) */
  CHUTEDYN_ACTUATOR_READ_NO_DATA = 1, /* nothing issued yet; *out untouched */
  CHUTEDYN_ACTUATOR_READ_ERROR = 2    /* a bus or software error; *out untouched */
} chutedyn_actuator_read_result;

typedef struct chutedyn_actuator_hook {
  void* context;
  /* Required. The latest commands issued at or before now_us. Called once
   * per step from the simulator's context; must not block. */
  chutedyn_actuator_read_result (*read)(void* context, uint64_t now_us,
                                        chutedyn_actuator_commands* out);
  /* Optional (may be NULL): back to the start, called by
   * chutedyn_actuator_adapter_reset(). */
  void (*reset)(void* context);
} chutedyn_actuator_hook;

typedef enum chutedyn_actuator_fallback {
  CHUTEDYN_ACTUATOR_FALLBACK_HOLD = 0,   /* keep the last valid command */
  CHUTEDYN_ACTUATOR_FALLBACK_NEUTRAL = 1 /* command 0 */
} chutedyn_actuator_fallback;

typedef struct chutedyn_actuator_config {
  uint32_t channels;     /* 1 .. CHUTEDYN_ACTUATOR_MAX_CHANNELS; the simulator's count */
  float step_s;          /* the simulator's step, > 0 */
  float stale_timeout_s; /* > 0: no new command for longer is the fallback */
  int32_t fallback;      /* a chutedyn_actuator_fallback */
  float max_rate_per_s;  /* >= 0, per second (full travel is 2); 0: no limit */
  float initial_command[CHUTEDYN_ACTUATOR_MAX_CHANNELS]; /* in [-1, 1]: the simulator's */
} chutedyn_actuator_config;

/* stale_timeout_s 0.5, hold, no rate limit, initial commands 0. */
chutedyn_actuator_config chutedyn_actuator_config_defaults(uint32_t channels, float step_s);

typedef enum chutedyn_actuator_fault_kind {
  CHUTEDYN_ACTUATOR_FAULT_NONE = 0,
  CHUTEDYN_ACTUATOR_FAULT_STUCK = 1,    /* the command is value, in [-1, 1] */
  CHUTEDYN_ACTUATOR_FAULT_REVERSED = 2, /* the command's sign is flipped (value unused) */
  CHUTEDYN_ACTUATOR_FAULT_OFFSET = 3    /* value (finite) is added, then clamped to [-1, 1] */
} chutedyn_actuator_fault_kind;

typedef struct chutedyn_actuator_fault {
  int32_t kind; /* a chutedyn_actuator_fault_kind */
  float value;
} chutedyn_actuator_fault;

/* Steps with each bit since init or reset (steps that succeeded only). */
typedef struct chutedyn_actuator_health {
  uint32_t no_command, not_finite, out_of_range, rate_limited, stale, fallback, fault_injected;
  uint32_t new_commands; /* sets of commands accepted as new */
} chutedyn_actuator_health;

/* What a step changes: kept by end_step(kept) only. */
typedef struct chutedyn_actuator_track {
  uint64_t last_timestamp_us;
  uint64_t step;                                /* steps kept since init or reset */
  uint64_t last_new_step;                       /* the step of the last new set (0 at the start) */
  uint32_t have_command;                        /* a new set has been seen */
  float wanted[CHUTEDYN_ACTUATOR_MAX_CHANNELS]; /* the last valid command */
  float output[CHUTEDYN_ACTUATOR_MAX_CHANNELS]; /* the limiter's, before faults */
  chutedyn_actuator_health health;
} chutedyn_actuator_track;

/* The caller's storage; its fields are the adapter's (read them, do not
 * write them). */
typedef struct chutedyn_actuator_adapter {
  chutedyn_actuator_hook hook;
  chutedyn_actuator_config config;
  uint64_t stale_steps; /* a new set older than this many steps is stale */
  float max_step;       /* max_rate_per_s * step_s; 0: no limit */
  chutedyn_actuator_fault fault[CHUTEDYN_ACTUATOR_MAX_CHANNELS];
  chutedyn_actuator_track track, trial;
  uint32_t initialised, in_step;
} chutedyn_actuator_adapter;

/* Checks the hook and the config (statuses 79 to 83 name the field;
 * an initial command outside [-1, 1] or not finite:
 * CHUTEDYN_STATUS_CONTROL_POSITION_INVALID) and starts the adapter, with no
 * faults. On failure the adapter is not initialised. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_actuator_adapter_init(
    chutedyn_actuator_adapter* adapter, const chutedyn_actuator_hook* hook,
    const chutedyn_actuator_config* config);

/* Back to the start (the hook's reset, if any); the faults stay set. */
CHUTEDYN_NODISCARD chutedyn_status
chutedyn_actuator_adapter_reset(chutedyn_actuator_adapter* adapter);

/* Sets (or, with kind NONE, clears) the fault of one channel, from the next
 * step on. CHUTEDYN_STATUS_CONTROL_CHANNEL_INVALID for a channel >=
 * channels, CHUTEDYN_STATUS_ACTUATOR_FAULT_INVALID for a bad fault. */
CHUTEDYN_NODISCARD chutedyn_status chutedyn_actuator_adapter_set_fault(
    chutedyn_actuator_adapter* adapter, uint32_t channel, const chutedyn_actuator_fault* fault);

/* The step's commands into commands[0, min(count, channels)) (the rest are
 * left as given) and its flags. An adapter not initialised, or a step begun
 * and not ended: FLAG_NO_COMMAND, commands left as given. */
uint32_t chutedyn_actuator_adapter_begin_step(chutedyn_actuator_adapter* adapter, uint64_t now_us,
                                              uint32_t count, float* commands);
/* kept nonzero: the step succeeded, keep what begin_step did. */
void chutedyn_actuator_adapter_end_step(chutedyn_actuator_adapter* adapter, int kept);

/* The adapter as a command source for chutedyn_step_commanded(). */
chutedyn_command_source chutedyn_actuator_adapter_source(chutedyn_actuator_adapter* adapter);

#ifdef __cplusplus
}
#endif

#endif /* CHUTEDYN_PORT_ACTUATOR_PORT_H */
