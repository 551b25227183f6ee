// The files of `stride simulate`: states.sto, outputs.sto (OpenSim storage),
// stride.csv (the 101-point stride table) and summary.yaml.
#pragma once
#include <string>

#include "common/table.h"
#include "simulate/measures.h"
#include "simulate/step.h"
#include "simulate/stride.h"

namespace stride {

// The header line of states.sto stating its signs (docs/output_files.md).
extern const char* const kCoordinateSigns;

Table statesTable(const RunnerModel& model, const StepResult& step);
Table outputsTable(const RunnerModel& model, const StepSimulator& sim, const StepResult& step);
Table strideTableCsv(const StrideTable& stride, const std::string& provenance);

// Write all four files into `dir` (which must exist), each atomically.
void writeSimulationFiles(const std::string& dir, const RunnerModel& model, const StepSimulator& sim,
                          const StepResult& step, const StrideTable& stride, const Measures& m,
                          const std::string& provenance);

}  // namespace stride
