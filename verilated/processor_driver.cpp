// SPDX-License-Identifier: Apache-2.0
#include "verilated/processor_driver.hpp"

#include <verilated.h>

#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "processor_models.inc"  // generated: includes and EMO_FOR_EACH_PROCESSOR_MODEL(X)
#include "verilated/model_instance.hpp"
#include "verilated/port_fields.hpp"

namespace emo::verilated {

namespace {

constexpr unsigned TagWidth = 16;
constexpr unsigned WordWidth = 32;
constexpr unsigned IndexWidth = 8;  // emo_processor's IndexW at MaxTableDepth entries
static_assert(MaxTableDepth == 1u << IndexWidth,
              "the index port is log2 of the table's depth wide");

// The operator is a hierarchy block when the build names one (docs/design.md §4, "The operator
// verilated once").
constexpr bool OperatorIsBlock = sizeof(EMO_OPERATOR_BLOCK_MODULE) > 1;

// Verilator 5.006 hands a dump to a hierarchy block's first instance only (a model's trace()
// calls the block's trace task for replica 0 alone); the driver hands it to the other replicas'
// operator models, as that task would: one level fewer. A flat model needs nothing.
template <class Model>
void trace_operator_blocks(Model&, VerilatedFstC*, int) {}
#ifdef EMO_OPERATOR_BLOCK_TRACE
extern "C" void EMO_OPERATOR_BLOCK_TRACE(void* handle, void* tfp, int levels, int options);
#define EMO_OPERATOR_BLOCK_HANDLE(root, r) \
  (root)                                   \
      .emo_processor_probe__DOT__u_processor__DOT__gen_replica__BRA__##r##__KET____DOT__u_operator__DOT__handle___05FV
void trace_other_operator_blocks(VerilatedFstC* fst, int levels,
                                 std::initializer_list<QData> handles) {
  if (levels <= 0) return;
  for (QData handle : handles)
    EMO_OPERATOR_BLOCK_TRACE(reinterpret_cast<void*>(handle), fst, levels - 1, 0);
}
#define EMO_TRACE_OPERATOR_BLOCKS(R)                                                         \
  [[maybe_unused]] void trace_operator_blocks([[maybe_unused]] Vemo_processor_r##R& model,   \
                                              VerilatedFstC* fst, int levels) {              \
    trace_other_operator_blocks(fst, levels, {EMO_OTHER_OPERATOR_BLOCKS_##R(*model.rootp)}); \
  }
EMO_FOR_EACH_PROCESSOR_MODEL(EMO_TRACE_OPERATOR_BLOCKS)
#undef EMO_TRACE_OPERATOR_BLOCKS
#endif

template <class Model, int Replicas>
class VerilatedProcessor final : public ProcessorDriver {
 public:
  // Tracing costs eval time even with no dump open, so a model is built traced only when a dump
  // is asked for (Verilator needs traceEverOn before the model exists).
  VerilatedProcessor(bool traced, int active) : active_(active) { build(traced); }

  void build(bool traced) {
    model_ = nullptr;
    instance_.reset();
    instance_ = std::make_unique<ModelInstance<Model>>(
        "emo_processor", typename ModelInstance<Model>::Options{traced}, [](Model& m) {
          m.clk_i = 0;
          m.en_i = 1;
          m.in_valid_i = 0;
          m.out_ready_i = 0;
          m.table_we_i = 0;
        });
    model_ = &instance_->model();
    traced_ = traced;
    cycles_ = 0;
  }

  int replicas() const override { return active_; }
  int model_replicas() const override { return Replicas; }

  void present(const Beat* beat) override {
    Model& m = *model_;
    m.in_valid_i = beat != nullptr;
    if (beat == nullptr) return;
    m.in_compact_i = beat->compact;
    for (int r = 0; r < active_; ++r) {
      const Slot& s = beat->slots[r];
      const unsigned bit = static_cast<unsigned>(r);
      const unsigned word = bit * WordWidth;
      set_field(m.in_slot_valid_i, bit, 1, s.valid);
      set_field(m.in_first_i, bit, 1, s.first);
      set_field(m.in_last_i, bit, 1, s.last);
      set_field(m.in_tag_i, bit * TagWidth, TagWidth, s.tag);
      set_field(m.in_a_i, word, WordWidth, s.c.a);
      if (beat->compact) {
        set_field(m.in_index_i, bit * IndexWidth, IndexWidth, s.index);
        continue;
      }
      set_field(m.in_x0_i, word, WordWidth, s.c.x0);
      set_field(m.in_dx_i, word, WordWidth, s.c.dx);
      set_field(m.in_y0_i, word, WordWidth, s.c.y0);
      set_field(m.in_dy_i, word, WordWidth, s.c.dy);
      set_field(m.in_w_i, word, WordWidth, s.c.w);
    }
  }

  // table_entry_i is emo_pkg::param_entry_t, packed x0 first: w is its lowest word.
  void write_table(std::uint16_t index, const ParameterTuple& entry) override {
    Model& m = *model_;
    m.table_we_i = 1;
    m.table_addr_i = static_cast<std::uint8_t>(index);
    const std::uint32_t words[] = {entry.w, entry.dy, entry.y0, entry.dx, entry.x0};
    for (unsigned i = 0; i < 5; ++i) set_field(m.table_entry_i, i * WordWidth, WordWidth, words[i]);
  }

  void set_out_ready(bool ready) override { model_->out_ready_i = ready; }
  void settle() override { model_->eval(); }
  bool in_ready() const override { return model_->in_ready_o; }
  bool out_valid() const override { return model_->out_valid_o; }

  void read_results(ResultBeat& beat) const override {
    const Model& m = *model_;
    for (int r = 0; r < active_; ++r) {
      const unsigned bit = static_cast<unsigned>(r);
      ResultSlot& s = beat.slots[r];
      s.valid = get_field(m.out_slot_valid_o, bit, 1);
      s.tag = static_cast<std::uint16_t>(get_field(m.out_tag_o, bit * TagWidth, TagWidth));
      s.es = get_field(m.out_es_o, bit * WordWidth, WordWidth);
    }
  }

  ProcessorObservation observe() const override {
    return {model_->stall_o != 0, model_->in_level_o, model_->out_level_o, model_->phase_o};
  }

  void tick_at(std::uint64_t rise_time_ps) override {
    model_->clk_i = 1;
    model_->eval();
    model_->table_we_i = 0;                                 // a write lasts one edge
    const std::uint64_t cycle = rise_time_ps / period_ps_;  // the clock's cycle since time 0
    wave_.sample(cycle, rise_time_ps);
    // Nothing in the RTL acts on the falling edge, so its evaluation can wait for the next
    // settle(), which sees the clock low with the next inputs; a dump needs it now, for its sample.
    model_->clk_i = 0;
    if (wave_.is_open()) {
      model_->eval();
      wave_.sample(cycle, rise_time_ps + period_ps_ / 2);
    }
    ++cycles_;
  }

  void open_wave(const WaveOptions& options, std::uint64_t period_ps) override {
    if (!traced_) {
      if (cycles_ != 0) throw std::logic_error("open_wave() after the processor has started");
      build(true);
    }
    period_ps_ = period_ps;
    if (OperatorIsBlock && (options.depth > 0 || !options.scope.empty())) {
      std::fprintf(stderr,
                   "emocosim: note: a wave scope or depth keeps each operator's ports but not its "
                   "units (the operator is a hierarchy block; docs/design.md §4)\n");
    }
    wave_.open(
        [this](VerilatedFstC* fst, int levels) {
          model_->trace(fst, levels);
          trace_operator_blocks(*model_, fst, levels);
        },
        options, model_->name());
  }
  bool wave_open() const override { return wave_.is_open(); }
  void close_wave() override { wave_.close(); }

  void set_probe(const ProbeVector& probe) override {
    static_assert(std::extent_v<std::remove_reference_t<decltype(model_->probe_i)>> == ProbeWords,
                  "verilated/sv/emo_processor_probe.sv's ProbeWords and ProbeWords differ");
    for (std::size_t i = 0; i < ProbeWords; ++i) model_->probe_i[i] = probe[i];
  }

 private:
  int active_;
  std::unique_ptr<ModelInstance<Model>> instance_;
  Model* model_ = nullptr;  // instance_'s
  WaveDump wave_;
  bool traced_ = false;
};

}  // namespace

std::string operator_ports_scope(int replica) {
  return "emo_processor.emo_processor_probe.u_processor.gen_replica[" + std::to_string(replica) +
         "].u_operator";
}

std::string operator_units_scope(int replica) {
  return OperatorIsBlock ? operator_ports_scope(replica) + "." + EMO_OPERATOR_BLOCK_MODULE
                         : operator_ports_scope(replica);
}

const std::vector<int>& built_replica_counts() {
  static const std::vector<int> counts = {
#define EMO_REPLICA_COUNT(R) R,
      EMO_FOR_EACH_PROCESSOR_MODEL(EMO_REPLICA_COUNT)
#undef EMO_REPLICA_COUNT
  };
  return counts;
}

int ungated_replica_count() {
#define EMO_UNGATED_COUNT(R) return R;
  EMO_UNGATED_PROCESSOR_MODEL(EMO_UNGATED_COUNT)
#undef EMO_UNGATED_COUNT
}

std::vector<int> runnable_replica_counts() {
  std::vector<int> counts;
  const int largest = built_replica_counts().empty() ? 0 : built_replica_counts().back();
  for (int r = 1; r <= largest; ++r) counts.push_back(r);
  return counts;
}

namespace {

std::string built_list() {
  std::string built;
  for (int r : built_replica_counts()) built += (built.empty() ? "" : ", ") + std::to_string(r);
  return built;
}

template <class Model, int R>
std::unique_ptr<ProcessorDriver> make_model(int replicas, const char* name) {
  const WaveOptions wave = WaveOptions::from_environment(name);
  auto dut = std::make_unique<VerilatedProcessor<Model, R>>(wave.enabled(), replicas);
  if (wave.enabled()) dut->open_wave(wave, 1000);
  return dut;
}

}  // namespace

std::unique_ptr<ProcessorDriver> make_processor(int replicas, StageGating gating,
                                                int model_replicas) {
  if (gating == StageGating::Ungated) {
    const int model = ungated_replica_count();
    if (replicas < 1 || replicas > model || (model_replicas != 0 && model_replicas != model)) {
      throw std::invalid_argument("the ungated emo_processor model has " + std::to_string(model) +
                                  " replicas, which cannot run " + std::to_string(replicas) +
                                  " (set EMO_UNGATED_REPLICAS)");
    }
#define EMO_MAKE_UNGATED(R) \
  return make_model<Vemo_processor_ungated_r##R, R>(replicas, "emo_processor_ungated_r" #R);
    EMO_UNGATED_PROCESSOR_MODEL(EMO_MAKE_UNGATED)
#undef EMO_MAKE_UNGATED
  }
  int model = model_replicas;
  if (model == 0) {
    for (int r : built_replica_counts()) {
      if (r >= replicas) {
        model = r;
        break;
      }
    }
  }
  if (replicas >= 1 && model >= replicas) {
#define EMO_MAKE_GATED(R) \
  if (model == R) return make_model<Vemo_processor_r##R, R>(replicas, "emo_processor_r" #R);
    EMO_FOR_EACH_PROCESSOR_MODEL(EMO_MAKE_GATED)
#undef EMO_MAKE_GATED
  }
  throw std::invalid_argument(
      "no emo_processor model can run " + std::to_string(replicas) + " replicas" +
      (model_replicas != 0 ? " on a model of " + std::to_string(model_replicas) : "") +
      " in this build (built: " + built_list() + "; set EMO_PROCESSOR_REPLICAS)");
}

}  // namespace emo::verilated
