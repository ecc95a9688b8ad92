#include "planners/ga/ga_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "planners/episode_record.h"
#include "planners/ga/parallel_for.h"
#include "planners/planned_flight.h"
#include "planners/training_run.h"

namespace farlab {

namespace {

constexpr double kNoFitness = -std::numeric_limits<double>::infinity();

std::string genes_text(std::span<const Gene> genes) {
  std::string s;
  s.reserve(genes.size());
  for (Gene g : genes) s.push_back(action_letter(static_cast<Action>(g)));
  return s;
}

std::vector<Gene> genes_from_text(const std::string& text, std::string_view what) {
  std::vector<Gene> genes;
  genes.reserve(text.size());
  for (char c : text) {
    const auto a = action_from_letter(std::string_view(&c, 1));
    if (!a) throw std::invalid_argument(std::string(what) + ": '" + c + "' is not an action letter");
    genes.push_back(static_cast<Gene>(*a));
  }
  return genes;
}

}  // namespace

GaPlanner::GaPlanner(std::shared_ptr<const Field> field, const PlannerValues& values, std::uint64_t seed)
    : Planner(std::move(field), values, seed),
      params_(ga_parameters().params(values_)),
      rng_(seed),
      home_(*field_),
      off_plan_(*field_),
      mask_(*field_, params_.mask_actions),
      training_fires_(field_, seed, params_.fresh_fire),
      best_fitness_(kNoFitness),
      best_flight_(genome_flight(decoder(), best_)) {}  // the home policy alone until trained

int GaPlanner::genome_length() const {
  if (params_.genome_length > 0) return params_.genome_length;
  // Twice the battery's steps: with masking, skipped genes fly no step.
  const Params& p = field().params();
  int steps = static_cast<int>(std::ceil(p.CE / p.E_base));
  if (p.max_steps) steps = std::min(steps, *p.max_steps);
  return 2 * std::max(steps, 1);
}

std::span<const Gene> GaPlanner::genome(const std::vector<Gene>& pool, int i) const {
  const auto length = static_cast<std::size_t>(genome_length());
  return std::span<const Gene>(pool).subspan(static_cast<std::size_t>(i) * length, length);
}

int GaPlanner::tournament() {
  int best = -1;
  for (int k = 0; k < params_.tournament_size; ++k) {
    const int i = static_cast<int>(rng_.below(static_cast<std::uint64_t>(params_.population)));
    if (best < 0 || fitness_[i] > fitness_[best] || (fitness_[i] == fitness_[best] && i < best)) best = i;
  }
  return best;
}

void GaPlanner::adopt_best(int i) {
  const auto g = genome(population_, i);
  best_.assign(g.begin(), g.end());
  best_fitness_ = fitness_[i];
  best_flight_ = genome_flight(decoder(), best_);
}

void GaPlanner::train(const TrainingBudget& budget, const ProgressCallback& progress, std::stop_token stop) {
  const TrainingRun run(budget, params_.generations, generations_done_, std::move(stop));
  converged_ = false;
  stagnant_ = 0;

  const int pop = params_.population;
  const auto length = static_cast<std::size_t>(genome_length());
  const auto gene_count = static_cast<std::size_t>(pop) * length;
  ParallelFor workers(params_.threads);
  const bool fresh_fire = params_.fresh_fire && field().dynamic();
  std::shared_ptr<const Field> fire;
  GenomeDecoder dec = decoder();
  const auto evaluate = [&](const std::vector<Gene>& pool, std::vector<double>& out) {
    fire = training_fires_.of_episode(static_cast<std::uint64_t>(generations_done_));
    dec.field = fire.get();
    out.resize(static_cast<std::size_t>(pop));
    workers.run(pop, [&](int i) { out[static_cast<std::size_t>(i)] = genome_fitness(dec, genome(pool, i)); });
  };
  if (population_.empty()) {  // the first generation
    population_.resize(gene_count);
    for (Gene& g : population_) g = static_cast<Gene>(rng_.below(kActionCount));
  }
  if (fitness_.size() != static_cast<std::size_t>(pop)) evaluate(population_, fitness_);

  std::vector<Gene> next(gene_count);
  std::vector<int> order(static_cast<std::size_t>(pop));
  while (generations_done_ < run.horizon() && !run.must_stop()) {
    // Elitism: the fittest genomes (ties: the earlier) pass unchanged.
    std::iota(order.begin(), order.end(), 0);
    const int elites = std::min(params_.elites, pop);
    std::partial_sort(order.begin(), order.begin() + elites, order.end(),
                      [&](int a, int b) { return fitness_[a] > fitness_[b] || (fitness_[a] == fitness_[b] && a < b); });
    for (int e = 0; e < elites; ++e)
      std::copy_n(population_.begin() + static_cast<std::ptrdiff_t>(order[e] * length), length,
                  next.begin() + static_cast<std::ptrdiff_t>(e * length));
    for (int child = elites; child < pop; child += 2) {
      const auto a = genome(population_, tournament()), b = genome(population_, tournament());
      Gene* c1 = next.data() + static_cast<std::size_t>(child) * length;
      Gene* c2 = child + 1 < pop ? c1 + length : nullptr;
      std::copy(a.begin(), a.end(), c1);
      if (c2) std::copy(b.begin(), b.end(), c2);
      if (rng_.uniform() < params_.crossover_rate) {
        // Two-point crossover: the genes in [lo, hi) come from the other parent.
        std::size_t lo = rng_.below(length + 1), hi = rng_.below(length + 1);
        if (lo > hi) std::swap(lo, hi);
        std::copy(b.begin() + static_cast<std::ptrdiff_t>(lo), b.begin() + static_cast<std::ptrdiff_t>(hi), c1 + lo);
        if (c2)
          std::copy(a.begin() + static_cast<std::ptrdiff_t>(lo), a.begin() + static_cast<std::ptrdiff_t>(hi), c2 + lo);
      }
      for (Gene* c : {c1, c2}) {
        if (!c) continue;
        for (std::size_t g = 0; g < length; ++g)
          if (rng_.uniform() < params_.mutation_rate) c[g] = static_cast<Gene>(rng_.below(kActionCount));
      }
    }
    population_.swap(next);
    ++generations_done_;
    evaluate(population_, fitness_);

    const int fittest = static_cast<int>(std::max_element(fitness_.begin(), fitness_.end()) - fitness_.begin());
    // On fresh fires fitness of one generation does not compare with another's: the fittest of
    // the last generation (the elites flown again on each new fire) is the best, and only the
    // budget ends training.
    if (fresh_fire) {
      adopt_best(fittest);
    } else if (fitness_[fittest] > best_fitness_) {
      adopt_best(fittest);
      stagnant_ = 0;
    } else {
      ++stagnant_;
    }
    const GenomeFlight flight = genome_flight(dec, genome(population_, fittest));
    TrainingRecord rec;
    rec.episode = generations_done_;
    EpisodeState s = start_episode(*dec.field);
    for (Action a : flight.actions) record_step(rec, step(*dec.field, s, a));
    rec.visited = s.visited_count;
    rec.extra = {fitness_[fittest], std::accumulate(fitness_.begin(), fitness_.end(), 0.0) / pop};
    records_.push_back(std::move(rec));
    run.report(progress, records_.back());
    if (!fresh_fire && stagnant_ >= params_.patience) {
      converged_ = true;  // Sec. IV-D: no improvement of the maximum fitness for a run of generations
      break;
    }
  }
}

Action GaPlanner::act(const Present& present) const {
  if (const auto planned = planned_action(best_flight_.states, best_flight_.actions, present.state(),
                                          [&] { return mask_.bits(present); }))
    return *planned;
  return field().dynamic() ? home_.act(present) : off_plan_.act(present);
}

CellOverlay GaPlanner::inspect(const EpisodeState& state) const {
  return inspect_actions(field(), state, [this](const EpisodeState& there) { return act(Present(field(), there)); });
}

nlohmann::json GaPlanner::save() const {
  nlohmann::json population = nlohmann::json::array();
  if (!population_.empty())
    for (int i = 0; i < params_.population; ++i) population.push_back(genes_text(genome(population_, i)));
  return {{"planner", "ga"},
          {"parameters", values_.to_json()},
          {"generations", generations_done_},
          {"best", genes_text(best_)},
          {"best_fitness", std::isfinite(best_fitness_) ? nlohmann::json(best_fitness_) : nlohmann::json()},
          {"population", population}};
}

void GaPlanner::load(const nlohmann::json& saved) {
  check_saved(saved);
  population_.clear();
  fitness_.clear();
  best_ = genes_from_text(saved.at("best").get<std::string>(), "ga.best");
  // The fitness on this planner's field, not the saved one: a planner carried over to an edited
  // field (the window's keep-training) must not measure new genomes against the old field's best.
  const nlohmann::json& fit = saved.at("best_fitness");
  best_fitness_ = fit.is_number() && !best_.empty() ? genome_fitness(decoder(), best_) : kNoFitness;
  best_flight_ = genome_flight(decoder(), best_);
  const auto length = static_cast<std::size_t>(genome_length());
  for (const nlohmann::json& g : saved.at("population")) {
    const std::vector<Gene> genes = genes_from_text(g.get<std::string>(), "ga.population");
    if (genes.size() != length) throw std::invalid_argument("ga.population: a genome of the wrong length");
    population_.insert(population_.end(), genes.begin(), genes.end());
  }
  if (!population_.empty() && population_.size() != length * static_cast<std::size_t>(params_.population))
    throw std::invalid_argument("ga.population: not as many genomes as the population parameter says");
  generations_done_ = saved.at("generations").get<int>();
  records_.clear();
}

}  // namespace farlab
