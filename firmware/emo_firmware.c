/* SPDX-License-Identifier: Apache-2.0 */
/* The Nios II firmware of the emotion co-processor (see emo_firmware.h and README.md).
 *
 * One command at a time: IDLE (wait for the command mailbox) -> DECODE -> for a run, PROGRAM ->
 * WAIT_STREAM -> WAIT_RESULTS, for a table load LOAD_TABLE -> REPORT (one response on the
 * response mailbox) -> IDLE. Every
 * state is written to EMO_SYS_FW_STATE as it is entered, so waveforms and fault reports show
 * where the firmware is. No globals: everything lives on the stack of emo_firmware_run. */
#include "firmware/emo_firmware.h"

#include <stdint.h>

#include "core/emo_regs.h"
#include "firmware/emo_hal.h"

#define WORD_BYTES             4u
#define DESCRIPTOR_BYTES       (EMO_DESC_WORDS * WORD_BYTES)
#define TABLE_DESCRIPTOR_BYTES (EMO_TDESC_WORDS * WORD_BYTES)
#define TABLE_ENTRY_BYTES      (EMO_TABLE_ENTRY_WORDS * WORD_BYTES)

/* first_invalid_word's answer for a valid descriptor: no word has this index. */
#define DESCRIPTOR_VALID EMO_DESC_WORDS

/* wait_irq's timeout argument that means "no timeout". */
#define WAIT_FOREVER 0u

/* wait_irq's line mask that waits on no line: a plain delay. */
#define NO_IRQ_LINES 0u

#define IRQ_MASK(line) (1u << (line))

/* Writing 1s to an engine's STATUS clears these bits. */
#define STATUS_CLEAR_ALL (EMO_STATUS_DONE | EMO_STATUS_ERROR)

/* A mailbox message: the pointer/detail word and the command/response word. */
typedef struct mailbox_message {
  uint32_t command;
  uint32_t pointer;
} mailbox_message_t;

/* What the firmware answers: a response code and its detail word. */
typedef struct fw_response {
  uint32_t code;
  uint32_t detail;
} fw_response_t;

/* One engine as a stage of a run: where its STATUS is, which line it interrupts on, the state
 * the firmware shows while waiting for it (and names if it times out), and the error it reports. */
typedef struct engine_stage {
  uint32_t base;
  uint32_t status_offset;
  uint32_t irq_line;
  uint32_t wait_state;
  uint32_t error_response;
} engine_stage_t;

static fw_response_t make_response(uint32_t code, uint32_t detail) {
  fw_response_t response;
  response.code = code;
  response.detail = detail;
  return response;
}

static void set_state(const emo_hal_t* hal, uint32_t state) {
  IOWR(hal, EMO_SYS_BASE, EMO_SYS_FW_STATE, state);
}

static uint32_t wait_irq(const emo_hal_t* hal, uint32_t line_mask, uint32_t timeout_cycles) {
  return hal->wait_irq(hal->context, line_mask, timeout_cycles);
}

uint32_t emo_fw_stage_timeout(uint32_t stream_bytes) {
  /* Saturate rather than wrap: a wrapped sum could be small or even 0, which wait_irq reads as
   * "no timeout" -- the opposite of what a huge stream needs. */
  const uint32_t max_bytes =
      (UINT32_MAX - EMO_FW_TIMEOUT_BASE_CYCLES) / EMO_FW_TIMEOUT_CYCLES_PER_BYTE;
  if (stream_bytes > max_bytes) {
    return UINT32_MAX;
  }
  return EMO_FW_TIMEOUT_BASE_CYCLES + EMO_FW_TIMEOUT_CYCLES_PER_BYTE * stream_bytes;
}

/* ---- Boot and the command mailbox --------------------------------------------------------- */

static void boot(const emo_hal_t* hal) {
  set_state(hal, EMO_FW_STATE_BOOT);
  /* The IDLE loop sleeps on the command mailbox's line, which only rises with this enabled. */
  IOWR(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_INTMASK, EMO_MBOX_INT_MESSAGE);
}

static void halt(const emo_hal_t* hal) {
  /* Nothing serves the mailbox any more: stop it interrupting a processor that has stopped. */
  IOWR(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_INTMASK, 0u);
  set_state(hal, EMO_FW_STATE_HALTED);
}

static mailbox_message_t receive_command(const emo_hal_t* hal) {
  mailbox_message_t message;
  set_state(hal, EMO_FW_STATE_IDLE);
  /* Re-check STATUS after every wake-up: the line says a message may be there, STATUS says it
   * is. Idle has no deadline, so the wait has no timeout. */
  while ((IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_STATUS) & EMO_MBOX_STATUS_PENDING) == 0u) {
    (void)wait_irq(hal, IRQ_MASK(EMO_IRQ_MBOX_CMD), WAIT_FOREVER);
  }
  /* POINTER first: reading COMMAND frees the mailbox, after which the CC may overwrite
   * POINTER with its next message. */
  message.pointer = IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_POINTER);
  message.command = IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_COMMAND);
  IOWR(hal, EMO_SYS_BASE, EMO_SYS_FW_COMMAND, message.command);
  return message;
}

/* ---- The response mailbox ----------------------------------------------------------------- */

static void wait_for_response_space(const emo_hal_t* hal) {
  /* The response mailbox is full while the CC has not read our previous response. Overwriting
   * it would lose that response and dropping ours would lose this one, and the CC owns the only
   * way out, so wait for as long as it takes. The response mailbox has no interrupt line to the
   * Nios II: poll, sleeping a few cycles between reads so as not to flood the interconnect. The
   * firmware stays in REPORT meanwhile, which is what a platform watchdog would see. */
  while ((IORD(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_STATUS) & EMO_MBOX_STATUS_FULL) != 0u) {
    (void)wait_irq(hal, NO_IRQ_LINES, EMO_FW_RESPONSE_POLL_CYCLES);
  }
}

static void respond(const emo_hal_t* hal, fw_response_t response) {
  set_state(hal, EMO_FW_STATE_REPORT);
  wait_for_response_space(hal);
  /* POINTER then COMMAND: writing COMMAND posts the message, so the detail must be there. */
  IOWR(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_POINTER, response.detail);
  IOWR(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_COMMAND, response.code);
}

/* ---- The run-cycle descriptor ------------------------------------------------------------- */

/* `bytes` from `pointer` lie in on-chip RAM, and `pointer` is word-aligned. */
static int block_fits_in_ram(uint32_t pointer, uint32_t bytes) {
  /* Below the RAM the subtraction wraps to a large offset, which the size check rejects. */
  const uint32_t offset = pointer - EMO_ONCHIP_RAM_BASE;
  /* The Nios II cannot load a word from an unaligned address. */
  if (offset % WORD_BYTES != 0u || bytes > EMO_ONCHIP_RAM_SIZE) {
    return 0;
  }
  return offset <= EMO_ONCHIP_RAM_SIZE - bytes;
}

static void read_descriptor(const emo_hal_t* hal, uint32_t pointer,
                            uint32_t descriptor[EMO_DESC_WORDS]) {
  uint32_t index;
  for (index = 0u; index < EMO_DESC_WORDS; ++index) {
    descriptor[index] = IORD(hal, pointer, index * WORD_BYTES);
  }
}

/* The index of the first descriptor word the engines cannot be programmed with, or
 * DESCRIPTOR_VALID. SEQUENCE, CRC and the host address take any value. */
static uint32_t first_invalid_word(const emo_hal_t* hal,
                                   const uint32_t descriptor[EMO_DESC_WORDS]) {
  const uint32_t replicas = descriptor[EMO_DESC_REPLICAS];
  if (replicas == 0u || replicas > EMO_FW_MAX_REPLICAS ||
      replicas > IORD(hal, EMO_SYS_BASE, EMO_SYS_REPLICAS)) {
    return EMO_DESC_REPLICAS;
  }
  if (descriptor[EMO_DESC_BEATS] == 0u) {
    return EMO_DESC_BEATS;
  }
  if (descriptor[EMO_DESC_BYTES] == 0u) {
    return EMO_DESC_BYTES;
  }
  if (descriptor[EMO_DESC_RESULTS] == 0u) {
    return EMO_DESC_RESULTS;
  }
  if (descriptor[EMO_DESC_FORM] != EMO_STREAM_FORM_PAPER &&
      descriptor[EMO_DESC_FORM] != EMO_STREAM_FORM_COMPACT) {
    return EMO_DESC_FORM;
  }
  return DESCRIPTOR_VALID;
}

/* ---- The engines -------------------------------------------------------------------------- */

static void program_engines(const emo_hal_t* hal, const uint32_t descriptor[EMO_DESC_WORDS]) {
  /* Clear the last run's DONE/ERROR first, or the waits below would take them for this run's. */
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_STATUS, STATUS_CLEAR_ALL);
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_STATUS, STATUS_CLEAR_ALL);

  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_REPLICAS, descriptor[EMO_DESC_REPLICAS]);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_BEATS, descriptor[EMO_DESC_BEATS]);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_BYTES, descriptor[EMO_DESC_BYTES]);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CRC, descriptor[EMO_DESC_CRC]);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_SEQUENCE, descriptor[EMO_DESC_SEQUENCE]);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_FORM, descriptor[EMO_DESC_FORM]);

  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_HOST_LO, descriptor[EMO_DESC_HOST_LO]);
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_HOST_HI, descriptor[EMO_DESC_HOST_HI]);
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_COUNT, descriptor[EMO_DESC_RESULTS]);

  /* The result engine first, so that FIFO-out is drained from the first result on and the
   * processor never stalls waiting for its reader to start. */
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE);
}

static void abort_engines(const emo_hal_t* hal) {
  /* The stream first: stop feeding the processor before its reader goes away. */
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CONTROL, EMO_CONTROL_ABORT);
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_CONTROL, EMO_CONTROL_ABORT);
}

/* Waits until the stage's engine is DONE (returns 1) or has failed (returns 0 with *failure
 * set): ERROR in its STATUS, a wait that times out, or a line that keeps waking the firmware
 * while the engine is still busy. The stream and result engines share the STATUS layout. */
static int wait_for_engine(const emo_hal_t* hal, const engine_stage_t* stage, uint32_t timeout,
                           fw_response_t* failure) {
  uint32_t spurious_wakeups = 0u;
  set_state(hal, stage->wait_state);
  for (;;) {
    /* STATUS is read before every wait, so an engine that finished before the first wait
     * (or between two) is seen without an interrupt. */
    const uint32_t status = IORD(hal, stage->base, stage->status_offset);
    if ((status & EMO_STATUS_ERROR) != 0u) {
      *failure = make_response(stage->error_response, status);
      return 0;
    }
    if ((status & EMO_STATUS_DONE) != 0u) {
      return 1;
    }
    if (spurious_wakeups == EMO_FW_MAX_SPURIOUS_WAKEUPS) {
      break;
    }
    if (wait_irq(hal, IRQ_MASK(stage->irq_line), timeout) == 0u) {
      break;
    }
    ++spurious_wakeups; /* until the next STATUS read shows otherwise */
  }
  *failure = make_response(EMO_RESP_ERR_TIMEOUT, stage->wait_state);
  return 0;
}

static engine_stage_t make_stage(uint32_t base, uint32_t status_offset, uint32_t irq_line,
                                 uint32_t wait_state, uint32_t error_response) {
  engine_stage_t stage;
  stage.base = base;
  stage.status_offset = status_offset;
  stage.irq_line = irq_line;
  stage.wait_state = wait_state;
  stage.error_response = error_response;
  return stage;
}

/* EMO_CMD_RUN_CYCLE: one attention cycle through the stream and result engines. */
static fw_response_t run_cycle(const emo_hal_t* hal, uint32_t pointer) {
  const engine_stage_t stream = make_stage(EMO_STREAM_BASE, EMO_STREAM_STATUS, EMO_IRQ_STREAM,
                                           EMO_FW_STATE_WAIT_STREAM, EMO_RESP_ERR_STREAM);
  const engine_stage_t result = make_stage(EMO_RESULT_BASE, EMO_RESULT_STATUS, EMO_IRQ_RESULT,
                                           EMO_FW_STATE_WAIT_RESULTS, EMO_RESP_ERR_RESULT);
  uint32_t descriptor[EMO_DESC_WORDS];
  uint32_t invalid_word;
  uint32_t timeout;
  fw_response_t failure;

  if (!block_fits_in_ram(pointer, DESCRIPTOR_BYTES)) {
    return make_response(EMO_RESP_ERR_DESCRIPTOR, EMO_FW_DETAIL_BAD_POINTER);
  }
  read_descriptor(hal, pointer, descriptor);
  invalid_word = first_invalid_word(hal, descriptor);
  if (invalid_word != DESCRIPTOR_VALID) {
    return make_response(EMO_RESP_ERR_DESCRIPTOR, invalid_word);
  }

  set_state(hal, EMO_FW_STATE_PROGRAM);
  program_engines(hal, descriptor);

  timeout = emo_fw_stage_timeout(descriptor[EMO_DESC_BYTES]);
  if (!wait_for_engine(hal, &stream, timeout, &failure) ||
      !wait_for_engine(hal, &result, timeout, &failure)) {
    /* Leave nothing running that could write into host memory after the CC has been told the
     * cycle failed. */
    abort_engines(hal);
    return failure;
  }
  return make_response(EMO_RESP_OK, IORD(hal, EMO_RESULT_BASE, EMO_RESULT_COUNT_DONE));
}

/* ---- The parameter table ------------------------------------------------------------------ */

/* EMO_CMD_LOAD_TABLE: copies the entries the CC left in on-chip RAM into the table port, then
 * checks what the port took against the descriptor. A load that fails leaves the table empty, so
 * that no compact stream can use half a table: the stream engine refuses every index then. */
static fw_response_t load_table(const emo_hal_t* hal, uint32_t pointer) {
  uint32_t descriptor[EMO_TDESC_WORDS];
  uint32_t index;
  uint32_t entries;
  uint32_t words;
  uint32_t fault = 0u;

  if (!block_fits_in_ram(pointer, TABLE_DESCRIPTOR_BYTES)) {
    return make_response(EMO_RESP_ERR_DESCRIPTOR, EMO_FW_DETAIL_BAD_POINTER);
  }
  for (index = 0u; index < EMO_TDESC_WORDS; ++index) {
    descriptor[index] = IORD(hal, pointer, index * WORD_BYTES);
  }
  entries = descriptor[EMO_TDESC_ENTRIES];
  if (entries == 0u || entries > IORD(hal, EMO_TABLE_BASE, EMO_TABLE_DEPTH) ||
      entries > EMO_ONCHIP_RAM_SIZE / TABLE_ENTRY_BYTES) {
    return make_response(EMO_RESP_ERR_DESCRIPTOR, EMO_TDESC_ENTRIES);
  }
  if (!block_fits_in_ram(descriptor[EMO_TDESC_ADDRESS], entries * TABLE_ENTRY_BYTES)) {
    return make_response(EMO_RESP_ERR_DESCRIPTOR, EMO_TDESC_ADDRESS);
  }

  set_state(hal, EMO_FW_STATE_LOAD_TABLE);
  IOWR(hal, EMO_TABLE_BASE, EMO_TABLE_CONTROL, EMO_TABLE_CONTROL_CLEAR);
  words = entries * EMO_TABLE_ENTRY_WORDS;
  for (index = 0u; index < words; ++index) {
    IOWR(hal, EMO_TABLE_BASE, EMO_TABLE_DATA,
         IORD(hal, descriptor[EMO_TDESC_ADDRESS], index * WORD_BYTES));
  }
  if ((IORD(hal, EMO_TABLE_BASE, EMO_TABLE_STATUS) & EMO_STATUS_ERROR) != 0u) {
    fault = EMO_TABLE_FAULT_REFUSED;
  } else if (IORD(hal, EMO_TABLE_BASE, EMO_TABLE_ENTRIES) != entries) {
    fault = EMO_TABLE_FAULT_SHORT;
  } else if (IORD(hal, EMO_TABLE_BASE, EMO_TABLE_CRC) != descriptor[EMO_TDESC_CRC]) {
    fault = EMO_TABLE_FAULT_CRC;
  }
  if (fault != 0u) {
    IOWR(hal, EMO_TABLE_BASE, EMO_TABLE_CONTROL, EMO_TABLE_CONTROL_CLEAR);
    return make_response(EMO_RESP_ERR_TABLE, fault);
  }
  return make_response(EMO_RESP_OK, entries);
}

/* ---- The main loop ------------------------------------------------------------------------ */

static fw_response_t serve(const emo_hal_t* hal, const mailbox_message_t* message) {
  switch (message->command) {
    case EMO_CMD_RUN_CYCLE:
      return run_cycle(hal, message->pointer);
    case EMO_CMD_LOAD_TABLE:
      return load_table(hal, message->pointer);
    case EMO_CMD_PING:
      return make_response(EMO_RESP_OK, message->pointer);
    case EMO_CMD_SHUTDOWN:
      return make_response(EMO_RESP_OK, 0u);
    default:
      return make_response(EMO_RESP_ERR_UNKNOWN_CMD, message->command);
  }
}

int emo_firmware_run(const emo_hal_t* hal) {
  boot(hal);
  for (;;) {
    const mailbox_message_t message = receive_command(hal);
    set_state(hal, EMO_FW_STATE_DECODE);
    respond(hal, serve(hal, &message));
    if (message.command == EMO_CMD_SHUTDOWN) {
      halt(hal);
      return 0;
    }
  }
}
