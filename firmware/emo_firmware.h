/* SPDX-License-Identifier: Apache-2.0 */
/* The Nios II firmware of the emotion co-processor: waits for the CC's commands on the command
 * mailbox, runs an attention cycle through the stream and result engines, and answers on the
 * response mailbox. It touches the hardware only through the emo_hal_t it is handed, so the same
 * code runs on the Nios II, inside the SystemC platform and against the unit tests' fake
 * register file. See firmware/README.md for the states and the protocol. */
#ifndef EMO_FIRMWARE_H
#define EMO_FIRMWARE_H

#include <stdint.h>

#include "firmware/emo_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The emotion processor is built with 1..16 replicas (hdl/emo_processor), so no stream can be
 * packed for more slots than that, whatever the processor reports. */
#define EMO_FW_MAX_REPLICAS 16u

/* Detail of EMO_RESP_ERR_DESCRIPTOR when the descriptor pointer itself is bad (not word-aligned
 * or without room for EMO_DESC_WORDS words inside on-chip RAM): no word index applies. */
#define EMO_FW_DETAIL_BAD_POINTER 0xFFFFFFFFu

/* Stage timeout, in Nios II cycles, for each wait on the stream and the result engine: a fixed
 * allowance for link latency and engine start-up plus a per-byte allowance for the stream itself.
 * Every link preset delivers a byte in well under a Nios II cycle (at a 100 MHz Nios II, a
 * 10 Gb/s link carries about 12 bytes a cycle), so two cycles a byte is a margin of an order of
 * magnitude or more: a timeout means something is broken, not slow. */
#define EMO_FW_TIMEOUT_BASE_CYCLES     1000000u
#define EMO_FW_TIMEOUT_CYCLES_PER_BYTE 2u

/* A wake-up from an engine's interrupt line that finds the engine neither done nor in error is
 * spurious; after this many in one stage the line is taken as stuck and the stage as timed out,
 * so that no hardware fault can keep the firmware in a wait loop forever. */
#define EMO_FW_MAX_SPURIOUS_WAKEUPS 16u

/* While the response mailbox is full (the CC has not read the previous response yet) the
 * firmware re-reads its STATUS every this many cycles. It never overwrites a response. */
#define EMO_FW_RESPONSE_POLL_CYCLES 100u

/* The timeout of one stage of a run over a stream of `stream_bytes` bytes (descriptor word
 * EMO_DESC_BYTES): EMO_FW_TIMEOUT_BASE_CYCLES + EMO_FW_TIMEOUT_CYCLES_PER_BYTE * stream_bytes,
 * saturated at UINT32_MAX (never 0, which would mean "wait forever" to wait_irq). The platform
 * and the tests use it to know when the firmware gives up. */
uint32_t emo_fw_stage_timeout(uint32_t stream_bytes);

/* The firmware's main loop: boots, then serves commands until EMO_CMD_SHUTDOWN, after which it
 * returns 0. Every command gets exactly one response. */
int emo_firmware_run(const emo_hal_t* hal);

#ifdef __cplusplus
}
#endif

#endif /* EMO_FIRMWARE_H */
