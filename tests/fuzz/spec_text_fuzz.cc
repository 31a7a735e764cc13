// Spec text (what users write most), parsed as each of the three specs a
// user feeds the binaries -- ExperimentSpec (then its range checks),
// TrainSpec (then ValidateTrainSpec) and SweepSpec (then every axis applied
// to its inline base).
#include <string>

#include "experiments/sweep_spec.pb.h"
#include "learning/train_spec.pb.h"
#include "learning/trainer.h"
#include "proto/experiment_spec.pb.h"
#include "proto/experiment_spec_validation.h"
#include "proto/field_path.h"
#include "proto/text_spec.h"
#include "tests/fuzz/fuzz_driver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  aio::proto::ExperimentSpec experiment;
  if (aio::ParseTextSpec(text, "fuzz", &experiment).ok()) {
    aio::ValidateExperimentSpec(experiment, "fuzz").IgnoreError();
  }
  aio::learning::TrainSpec train;
  if (aio::ParseTextSpec(text, "fuzz", &train).ok()) aio::ValidateTrainSpec(train).IgnoreError();
  aio::experiments::SweepSpec sweep;
  if (aio::ParseTextSpec(text, "fuzz", &sweep).ok()) {
    google::protobuf::Message* base =
        sweep.has_train() ? static_cast<google::protobuf::Message*>(sweep.mutable_train())
                          : static_cast<google::protobuf::Message*>(sweep.mutable_experiment());
    for (const auto& axis : sweep.axes()) {
      for (const auto& value : axis.values()) {
        aio::SetFieldPath(base, axis.path(), value).IgnoreError();
      }
    }
  }
  return 0;
}
