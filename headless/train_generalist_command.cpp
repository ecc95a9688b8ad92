#include <fmt/format.h>

#include <memory>
#include <optional>
#include <stop_token>

#include "headless/command.h"
#include "headless/interrupt_flag.h"
#include "headless/numeric_flags.h"
#include "headless/output_path.h"
#include "headless/progress_bar.h"
#include "planners/generalist/generalist_training.h"

namespace farlab::headless {

namespace {

struct TrainGeneralistOptions {
  GeneralistTraining training;
  std::string out;
};

// The command that makes a model, as its file records it: every setting, so that the line
// alone makes the same file again; not --out, so that where it was written is no part of it.
std::string command_line(const GeneralistTraining& t) {
  return fmt::format(
      "farlab-headless train-generalist --fields {} --seed {} --epochs {} --hidden {} --hidden-layers {} "
      "--learning-rate {} --batch {} --exact-limit {}",
      t.fields, t.seed, t.epochs, t.hidden, t.hidden_layers, t.learning_rate, t.batch, t.exact_limit);
}

int run_train_generalist(const TrainGeneralistOptions& o) {
  check_output_path("--out", o.out);
  std::optional<InterruptFlag> interrupted(std::in_place);
  std::stop_source stop;
  std::optional<ProgressBar> bar;
  std::string phase;
  const std::optional<GeneralistModel> model = train_generalist(
      o.training, command_line(o.training),
      [&](const GeneralistProgress& p) {
        if (interrupted->raised()) stop.request_stop();
        if (p.phase != phase) {
          if (bar) bar->finish();
          phase = p.phase;
          bar.emplace(p.phase);
        }
        bar->update(p.done, p.total, p.phase == "epochs" ? fmt::format("loss {:.4f}", p.loss) : std::string());
      },
      stop.get_token());
  if (bar) bar->finish();
  interrupted.reset();
  if (!model) {
    fmt::print(stderr, "farlab-headless: interrupted, nothing written\n");
    return 130;
  }
  model->write(o.out);
  const nlohmann::json& last = model->training.at("curve").empty() ? nlohmann::json() : model->training["curve"].back();
  fmt::print("{} fields ({} imitated), {} samples, {} epochs{}\nwrote {}\n", o.training.fields,
             model->training.at("fields_imitated").get<int>(), model->training.at("samples").get<long>(),
             o.training.epochs,
             last.is_object() ? fmt::format(": loss {:.4f}, agreement with the oracle {:.3f}",
                                            last.at("loss").get<double>(), last.at("agreement").get<double>())
                              : std::string(),
             o.out);
  return 0;
}

}  // namespace

void add_train_generalist_command(CLI::App& app, CommandRun& run) {
  auto o = std::make_shared<TrainGeneralistOptions>();
  CLI::App* sub = app.add_subcommand(
      "train-generalist",
      "Train the generalist's model from nothing (docs/generalist.md): draw --fields static fields (field seeds "
      "from 1000000 up), plan each with the exact oracle and imitate its choices; writes --out "
      "(farlab-generalist/1); the same flags give the same file on every machine; Ctrl-C stops and writes nothing");
  GeneralistTraining& t = o->training;
  add_number_flag(*sub, "--fields", t.fields, "training fields drawn (default 2000)", IntegerRange<int>{1, 10'000'000});
  add_number_flag(*sub, "--seed", t.seed, "the fields' draw, the initial weights and the sample order (default 1)",
                  kSeeds);
  add_number_flag(*sub, "--epochs", t.epochs, "passes over the samples (default 30)", IntegerRange<int>{0, 100000});
  add_number_flag(*sub, "--hidden", t.hidden, "width of each hidden layer (default 64)", IntegerRange<int>{1, 1024});
  add_number_flag(*sub, "--hidden-layers", t.hidden_layers, "hidden layers (default 2)", IntegerRange<int>{0, 6});
  add_number_flag(*sub, "--learning-rate", t.learning_rate, "Adam's learning rate (default 0.001)",
                  RealRange{0, 1, true});
  add_number_flag(*sub, "--batch", t.batch, "samples per Adam step (default 64)", IntegerRange<int>{1, 1'000'000});
  add_number_flag(*sub, "--exact-limit", t.exact_limit,
                  "leave out fields whose oracle would search more candidates than this (default 18)",
                  IntegerRange<int>{1, 22});
  sub->add_option("--out", o->out, "the model file to write")->required();
  sub->callback([o, &run] { run = [o] { return run_train_generalist(*o); }; });
}

}  // namespace farlab::headless
