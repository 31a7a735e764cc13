#include "proto/text_spec.h"

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "google/protobuf/descriptor.h"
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

// The message's `base` field, when its type has one (a singular string).
const google::protobuf::FieldDescriptor* BaseField(const google::protobuf::Message& m) {
  const google::protobuf::FieldDescriptor* f =
      m.GetDescriptor()->FindFieldByName("base");
  if (f == nullptr || f->is_repeated() ||
      f->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_STRING) {
    return nullptr;
  }
  return f;
}

absl::Status ResolveBase(const std::string& source, std::vector<std::string>* chain,
                         google::protobuf::Message* out);

// Reads `path` into `out` and resolves its base chain; `chain` holds the
// files that led here (for the cycle check and the error text).
absl::Status ReadWithBase(const std::string& path, std::vector<std::string>* chain,
                          google::protobuf::Message* out) {
  ASSIGN_OR_RETURN(const std::string text, ReadFileToString(path));
  RETURN_IF_ERROR(ParseTextSpec(text, path, out));
  return ResolveBase(path, chain, out);
}

absl::Status ResolveBase(const std::string& source, std::vector<std::string>* chain,
                         google::protobuf::Message* out) {
  const google::protobuf::FieldDescriptor* field = BaseField(*out);
  const google::protobuf::Reflection* refl = out->GetReflection();
  if (field == nullptr || !refl->HasField(*out, field)) return absl::OkStatus();
  const std::string named = refl->GetString(*out, field);
  const std::string base_path = ResolveInputPath(named);
  chain->push_back(source);
  if (std::find(chain->begin(), chain->end(), base_path) != chain->end()) {
    return absl::InvalidArgumentError(absl::StrCat(
        source, ": base: \"", named, "\": a cycle: ", absl::StrJoin(*chain, " -> "),
        " -> ", base_path));
  }
  std::unique_ptr<google::protobuf::Message> base(out->New());
  const absl::Status read = ReadWithBase(base_path, chain, base.get());
  if (!read.ok()) {
    return absl::Status(read.code(), absl::StrCat(source, ": base: \"", named,
                                                  "\": ", read.message()));
  }
  chain->pop_back();
  refl->ClearField(out, field);
  OverlayMessage(*out, base.get());
  refl->Swap(out, base.get());
  return absl::OkStatus();
}

}  // namespace

absl::Status ResolveTextSpecBase(const std::string& source,
                                 google::protobuf::Message* message) {
  std::vector<std::string> chain;
  return ResolveBase(source, &chain, message);
}

void OverlayMessage(const google::protobuf::Message& over,
                    google::protobuf::Message* under) {
  const google::protobuf::Reflection* refl = over.GetReflection();
  std::vector<const google::protobuf::FieldDescriptor*> fields;
  refl->ListFields(over, &fields);
  for (const google::protobuf::FieldDescriptor* f : fields) {
    if (!f->is_repeated() &&
        f->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) {
      OverlayMessage(refl->GetMessage(over, f), refl->MutableMessage(under, f));
      continue;
    }
    // A value or a list: `over` with only this field, merged onto `under`
    // with the field cleared (MergeFrom sets a value, appends a list).
    std::unique_ptr<google::protobuf::Message> piece(over.New());
    piece->CopyFrom(over);
    std::vector<const google::protobuf::FieldDescriptor*> others;
    refl->ListFields(*piece, &others);
    for (const google::protobuf::FieldDescriptor* o : others) {
      if (o != f) refl->ClearField(piece.get(), o);
    }
    refl->ClearField(under, f);
    under->MergeFrom(*piece);
  }
}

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
  std::vector<std::string> chain;
  return ReadWithBase(path, &chain, out);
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
