#include "optimize/optimizer_registry.h"

#include "optimize/chain.h"
#include "optimize/cmaes.h"
#include "optimize/nlopt_gradient.h"
#include "optimize/nlopt_optimizer.h"
#include "optimize/simulated_annealing.h"

namespace stride {

namespace {
std::map<std::string, OptimizerFactory> builtIns() {
    std::map<std::string, OptimizerFactory> m;
    m["simulated_annealing"] = [](const Config& c) {
        return std::make_unique<SimulatedAnnealing>(SimulatedAnnealingOptions::fromConfig(c), c);
    };
    m["cmaes"] = [](const Config& c) { return std::make_unique<Cmaes>(CmaesOptions::fromConfig(c)); };
    m["nlopt"] = [](const Config& c) -> std::unique_ptr<Optimizer> {
        // Derivative-based algorithms get finite-difference gradients.
        if (c.has("algorithm") && NloptGradientOptions::handles(c.string("algorithm")))
            return std::make_unique<NloptGradientOptimizer>(NloptGradientOptions::fromConfig(c), c);
        return std::make_unique<NloptOptimizer>(NloptOptions::fromConfig(c), c);
    };
    return m;
}
}  // namespace

std::map<std::string, OptimizerFactory>& optimizerRegistry() {
    static std::map<std::string, OptimizerFactory> registry = builtIns();
    return registry;
}

std::unique_ptr<Optimizer> makeOptimizer(const Config& node) {
    if (node.isSequence()) {
        // A chain (optimize/chain.h): each stage a map, with an optional budget.
        if (node.size() == 0) node.fail("a chain of optimizers needs at least one stage");
        std::vector<ChainStage> stages;
        for (std::size_t k = 0; k < node.size(); ++k) {
            const Config stage = node.at(k);
            if (!stage.isMap()) stage.fail("expected a map with the stage's type and options");
            ChainStage s;
            YAML::Node options = YAML::Clone(stage.node());
            if (stage.has("budget")) {
                const Config b = stage["budget"];
                b.allowOnly({"evaluations"});
                s.maxEvaluations = b.integer("evaluations");
                if (s.maxEvaluations <= 0) b["evaluations"].fail("must be positive");
                options.remove("budget");
            }
            s.optimizer = makeOptimizer(stage.derived(options, stage.path()));
            stages.push_back(std::move(s));
        }
        return std::make_unique<ChainOptimizer>(std::move(stages));
    }
    if (!node.isMap()) node.fail("expected a map with the optimizer's type and options");
    const std::string type = node.string("type");
    const auto& registry = optimizerRegistry();
    const auto it = registry.find(type);
    if (it == registry.end()) {
        std::string names;
        for (const auto& kv : registry) names += (names.empty() ? "" : ", ") + kv.first;
        node["type"].fail("unknown optimizer '" + type + "' (known: " + names + ")");
    }
    return it->second(node);
}

}  // namespace stride
