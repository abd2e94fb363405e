/* SPDX-License-Identifier: Apache-2.0 */
/* The platform's Avalon address map and register layout, shared by the Nios II firmware
 * (firmware/), the SystemC platform model (cosim/) and the host. Byte addresses; every register
 * is 32 bits. */
#ifndef EMO_REGS_H
#define EMO_REGS_H

/* On-chip RAM: the CC writes command descriptors here over the link. */
#define EMO_ONCHIP_RAM_BASE 0x00000000u
#define EMO_ONCHIP_RAM_SIZE 0x00010000u

/* Mailboxes, modelled on Altera's Avalon Mailbox (simple). The sender writes POINTER then
 * COMMAND; the receiver reads POINTER then COMMAND, which frees the mailbox. */
#define EMO_MBOX_CMD_BASE       0x00010000u /* CC -> Nios II: commands */
#define EMO_MBOX_RESP_BASE      0x00010020u /* Nios II -> CC: responses */
#define EMO_MBOX_COMMAND        0x0u
#define EMO_MBOX_POINTER        0x4u
#define EMO_MBOX_STATUS         0x8u
#define EMO_MBOX_INTMASK        0xCu
#define EMO_MBOX_STATUS_PENDING 0x1u /* a message is waiting */
#define EMO_MBOX_STATUS_FULL    0x2u /* a new message would be refused */
#define EMO_MBOX_INT_MESSAGE    0x1u /* interrupt while a message is pending */
#define EMO_MBOX_INT_SPACE      0x2u /* interrupt while there is space */

/* Stream engine: takes the CC's packed beat stream from the link's receive window and feeds
 * FIFO-in of the emotion processor. */
#define EMO_STREAM_BASE    0x00010100u
#define EMO_STREAM_CONTROL 0x00u /* write: bit 0 start, bit 1 abort, bit 2 interrupt enable */
#define EMO_STREAM_STATUS                                                                  \
  0x04u /* read: bit 0 busy, bit 1 done, bit 2 error, [15:8] error code; write 1s to clear \
           done/error */
#define EMO_STREAM_REPLICAS 0x08u /* slots per beat the stream is packed for */
#define EMO_STREAM_BEATS    0x0Cu /* beats to deliver */
#define EMO_STREAM_BYTES    0x10u /* stream length in bytes */
#define EMO_STREAM_CRC      0x14u /* expected CRC-32 of the stream bytes */
#define EMO_STREAM_SEQUENCE \
  0x18u /* the attention cycle's sequence number, checked against the stream header */
#define EMO_STREAM_FORM       0x1Cu /* EMO_STREAM_FORM_*: the beat form the stream is packed in */
#define EMO_STREAM_BEATS_DONE 0x20u /* read: beats delivered to FIFO-in so far */
#define EMO_STREAM_BYTES_DONE 0x24u /* read: stream bytes received so far */

#define EMO_STREAM_FORM_PAPER   0u /* every operand in each slot, 24 bytes (the paper's) */
#define EMO_STREAM_FORM_COMPACT 1u /* the appraisal and a parameter table index per slot */

/* Result engine: drains FIFO-out and writes result records into host memory over the link. */
#define EMO_RESULT_BASE       0x00010200u
#define EMO_RESULT_CONTROL    0x00u /* write: bit 0 start, bit 1 abort, bit 2 interrupt enable */
#define EMO_RESULT_STATUS     0x04u /* as EMO_STREAM_STATUS */
#define EMO_RESULT_HOST_LO    0x08u /* destination in host memory, low word */
#define EMO_RESULT_HOST_HI    0x0Cu /* high word */
#define EMO_RESULT_COUNT      0x10u /* results to deliver */
#define EMO_RESULT_COUNT_DONE 0x14u /* read: results written so far */

/* System registers: the firmware's state (for waveforms and fault reports) and the processor. */
#define EMO_SYS_BASE       0x00010300u
#define EMO_SYS_FW_STATE   0x00u /* firmware writes its EMO_FW_STATE_* here */
#define EMO_SYS_FW_COMMAND 0x04u /* firmware writes the command it is serving */
#define EMO_SYS_REPLICAS   0x08u /* read: replicas of the processor */

#define EMO_CONTROL_START             0x1u
#define EMO_CONTROL_ABORT             0x2u
#define EMO_CONTROL_IRQ_ENABLE        0x4u
#define EMO_STATUS_BUSY               0x1u
#define EMO_STATUS_DONE               0x2u
#define EMO_STATUS_ERROR              0x4u
#define EMO_STATUS_ERROR_CODE(status) (((status) >> 8) & 0xFFu)

/* Stream engine error codes. */
#define EMO_STREAM_ERR_NONE     0u
#define EMO_STREAM_ERR_CRC      1u /* the received bytes do not match EMO_STREAM_CRC */
#define EMO_STREAM_ERR_SEQUENCE 2u /* the stream header's sequence is not EMO_STREAM_SEQUENCE */
#define EMO_STREAM_ERR_FORMAT   3u /* a beat record is malformed or the beats overrun the length */
#define EMO_STREAM_ERR_REPLICAS                                    \
  4u /* the stream is packed for more slots than the processor has \
      */
#define EMO_STREAM_ERR_INDEX \
  5u /* a compact slot names an entry beyond the loaded parameter table */

/* Parameter table port: the firmware writes the processor's parameter table through it, entry by
 * entry, each EMO_TABLE_ENTRY_WORDS words x0, dx, y0, dy, w; the port counts the entries and
 * keeps the CRC-32 of the bytes written (each word little-endian), which the firmware compares
 * with the load's descriptor. */
#define EMO_TABLE_BASE    0x00010400u
#define EMO_TABLE_CONTROL 0x00u /* write: bit 0 clear (no entries, CRC restarted) */
#define EMO_TABLE_DATA    0x04u /* write: the next word of the next entry */
#define EMO_TABLE_ENTRIES 0x08u /* read: entries written since the last clear */
#define EMO_TABLE_CRC     0x0Cu /* read: CRC-32 of the words written since the last clear */
#define EMO_TABLE_DEPTH   0x10u /* read: the table's entries as built */
#define EMO_TABLE_STATUS \
  0x14u /* read: bit 2 error (a word refused: table full or a stream running) */
#define EMO_TABLE_CONTROL_CLEAR 0x1u
#define EMO_TABLE_ENTRY_WORDS   5u

/* Nios II interrupt lines. */
#define EMO_IRQ_MBOX_CMD 0u
#define EMO_IRQ_STREAM   1u
#define EMO_IRQ_RESULT   2u

/* Commands (CC -> Nios II, EMO_MBOX_COMMAND). POINTER is the on-chip RAM address of a
 * command descriptor of EMO_DESC_WORDS words. */
#define EMO_CMD_RUN_CYCLE 0x52554E31u /* "RUN1": process one attention cycle */
#define EMO_CMD_PING      0x50494E47u /* "PING": answer EMO_RESP_OK at once, POINTER echoed */
#define EMO_CMD_SHUTDOWN  0x48414C54u /* "HALT": answer EMO_RESP_OK and stop */
#define EMO_CMD_LOAD_TABLE \
  0x54424C31u /* "TBL1": load the parameter table; POINTER: a table descriptor */

/* Command descriptor of EMO_CMD_RUN_CYCLE, words at POINTER + 4 * index. */
#define EMO_DESC_SEQUENCE 0u
#define EMO_DESC_REPLICAS 1u
#define EMO_DESC_BEATS    2u
#define EMO_DESC_BYTES    3u
#define EMO_DESC_CRC      4u
#define EMO_DESC_RESULTS  5u
#define EMO_DESC_HOST_LO  6u
#define EMO_DESC_HOST_HI  7u
#define EMO_DESC_FORM     8u /* EMO_STREAM_FORM_* */
#define EMO_DESC_WORDS    9u

/* Table descriptor of EMO_CMD_LOAD_TABLE: the entries lie in on-chip RAM at ADDRESS, each
 * EMO_TABLE_ENTRY_WORDS words; CRC is the CRC-32 of those bytes as the CC sent them. */
#define EMO_TDESC_ENTRIES 0u
#define EMO_TDESC_ADDRESS 1u
#define EMO_TDESC_CRC     2u
#define EMO_TDESC_WORDS   3u

/* Responses (Nios II -> CC, EMO_MBOX_COMMAND); POINTER carries the detail word. */
#define EMO_RESP_OK              0x4F4B0000u /* POINTER: results delivered (RUN) or the echo (PING) */
#define EMO_RESP_ERR_UNKNOWN_CMD 0x45520001u /* POINTER: the command received */
#define EMO_RESP_ERR_STREAM      0x45520002u /* POINTER: stream STATUS (error code in [15:8]) */
#define EMO_RESP_ERR_RESULT      0x45520003u /* POINTER: result STATUS */
#define EMO_RESP_ERR_TIMEOUT     0x45520004u /* POINTER: EMO_FW_STATE_* of the stage that timed out */
#define EMO_RESP_ERR_DESCRIPTOR                                                              \
  0x45520005u                          /* POINTER: the descriptor word index that is invalid \
                                        */
#define EMO_RESP_ERR_TABLE 0x45520006u /* POINTER: EMO_TABLE_FAULT_*; the table is left empty */

/* Why a table load failed. */
#define EMO_TABLE_FAULT_CRC     1u /* the entries written do not match the descriptor's CRC-32 */
#define EMO_TABLE_FAULT_SHORT   2u /* the port holds fewer entries than the descriptor names */
#define EMO_TABLE_FAULT_REFUSED 3u /* the port refused a word (its STATUS error bit) */

/* Firmware states, written to EMO_SYS_FW_STATE. */
#define EMO_FW_STATE_BOOT         0u
#define EMO_FW_STATE_IDLE         1u /* waiting for a command */
#define EMO_FW_STATE_DECODE       2u
#define EMO_FW_STATE_PROGRAM      3u /* programming the engines */
#define EMO_FW_STATE_WAIT_STREAM  4u /* the stream engine is feeding FIFO-in */
#define EMO_FW_STATE_WAIT_RESULTS 5u /* the result engine is draining FIFO-out */
#define EMO_FW_STATE_REPORT       6u
#define EMO_FW_STATE_HALTED       7u
#define EMO_FW_STATE_LOAD_TABLE   8u /* copying a parameter table into the table port */

#endif /* EMO_REGS_H */
