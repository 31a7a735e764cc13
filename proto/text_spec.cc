#include "proto/text_spec.h"

#include <fstream>
#include <sstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "google/protobuf/io/tokenizer.h"
#include "google/protobuf/text_format.h"

namespace aio {
namespace {

// Collects every parser complaint with its 1-based position.
class SpecErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  explicit SpecErrorCollector(absl::string_view source) : source_(source) {}

  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    errors_.push_back(
        absl::StrCat(source_, ":", line + 1, ":", column + 1, ": ", message));
  }
  void AddWarning(int line, google::protobuf::io::ColumnNumber column,
                  const std::string& message) override {
    AddError(line, column, absl::StrCat("warning: ", message));
  }

  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::string source_;
  std::vector<std::string> errors_;
};

}  // namespace

absl::Status ParseTextSpec(absl::string_view text, absl::string_view source_name,
                           google::protobuf::Message* out) {
  SpecErrorCollector collector(source_name);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  out->Clear();
  const bool ok =
      parser.ParseFromString(std::string(text), out) && collector.errors().empty();
  if (ok) return absl::OkStatus();
  if (collector.errors().empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(source_name, ": not a valid ", out->GetTypeName()));
  }
  return absl::InvalidArgumentError(absl::StrJoin(collector.errors(), "\n"));
}

absl::Status ReadTextSpecFile(const std::string& path,
                              google::protobuf::Message* out) {
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  return ParseTextSpec(text, path, out);
}

std::string ToTextSpec(const google::protobuf::Message& message) {
  std::string text;
  google::protobuf::TextFormat::PrintToString(message, &text);
  return text;
}

absl::Status WriteTextSpecFileAtomic(const std::string& path,
                                     const google::protobuf::Message& message) {
  return WriteFileAtomic(path, ToTextSpec(message));
}

}  // namespace aio
