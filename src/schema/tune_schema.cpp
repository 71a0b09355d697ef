// Robust-tune files (`stickslip tune --robust`, docs/commands/tune.md): the keys of
// tune/robust.cpp, its "uncertainty" the map file's.
#include "schema/schemas.hpp"

namespace stickslip::schema {

Json tune_schema() {
    Json quantile = ObjectSchema("The q-quantile of the per-sample costs: the ⌈q n⌉-th smallest of n")
                        .required("quantile", number("q, strictly between 0 and 1", json::Range{"", 0.0, 1.0, true, true}))
                        .build();
    Json statistic = {{"description", "What the per-sample costs are reduced to (default \"mean\": the expected cost)"},
                      {"anyOf", Json::array({{{"const", "mean"}}, quantile})}};
    ObjectSchema root("A robust objective for stickslip tune: every gain set is scored on the same plants drawn from "
                      "these distributions, with the controllers and the observer of the nominal scenario");
    root.required("uncertainty", uncertainty_schema("An uncertain plant, as a map's: every gain set also runs the "
                                                    "scenarios on `samples` plants drawn from these distributions",
                                                    "Sampled plants (each runs every scenario)"));
    root.key("statistic", statistic);
    return document("stickslip robust-tune file", "docs/commands/tune.md#robust-objective", root);
}

}  // namespace stickslip::schema
