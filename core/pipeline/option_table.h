#pragma once
// The options of a run that a user tunes, as one table: each with the command line's flag
// (`triact run --FLAG`), a group, a one-line help, its kind and sensible bounds, and how to
// read and write it in PipelineOptions. `triact run` registers its flags from it and the
// workbench's Options panel builds its fields from it, so both set the same structs with
// the same names. PipelineOptions::check() still has the last word on a value.

#include <string>
#include <vector>

#include "core/pipeline/run_controller.h"

namespace triact {

struct PipelineOptionField {
  enum class Kind { kInt, kDouble, kBool };
  const char* flag;   // without "--"
  const char* group;  // "Tracking", "Hand", "Recognition", "Run"
  const char* help;
  Kind kind;
  double min, max;  // for the panel's fields; bool: 0 and 1
  double (*get)(const PipelineOptions&);
  void (*set)(PipelineOptions&, double);
};

const std::vector<PipelineOptionField>& pipelineOptionFields();
// The field with flag `flag`, or nullptr.
const PipelineOptionField* findPipelineOption(const std::string& flag);

}  // namespace triact
