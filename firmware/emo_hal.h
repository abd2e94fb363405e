/* SPDX-License-Identifier: Apache-2.0 */
/* The firmware's register-access layer, in the manner of Altera's HAL IORD/IOWR: every device
 * access goes through it, so the same firmware runs on the Nios II, in the SystemC platform
 * (where each access is a TLM transaction on the Avalon interconnect) and in unit tests (a fake
 * register file). No globals: the firmware is handed the HAL it runs on. */
#ifndef EMO_HAL_H
#define EMO_HAL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct emo_hal {
  void* context;
  uint32_t (*read32)(void* context, uint32_t address);
  void (*write32)(void* context, uint32_t address, uint32_t value);
  /* Sleeps until one of the interrupt lines in `line_mask` is asserted, or `timeout_cycles`
   * Nios II clock cycles pass (0: no timeout). Returns the asserted lines of the mask (0 on
   * timeout). On hardware: the ISRs set flags the main loop waits on. */
  uint32_t (*wait_irq)(void* context, uint32_t line_mask, uint32_t timeout_cycles);
} emo_hal_t;

#define IORD(hal, base, offset)        ((hal)->read32((hal)->context, (base) + (offset)))
#define IOWR(hal, base, offset, value) ((hal)->write32((hal)->context, (base) + (offset), (value)))

#ifdef __cplusplus
}
#endif

#endif /* EMO_HAL_H */
