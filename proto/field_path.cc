#include "proto/field_path.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/text_format.h"

namespace aio {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

constexpr int kAll = -1;   // `[*]`
constexpr int kNone = -2;  // no index

struct Segment {
  std::string name;
  int index = kNone;
};

// What every error starts with.
std::string Where(absl::string_view path, absl::string_view value) {
  return absl::StrCat("path \"", path, "\" = \"", value, "\": ");
}

absl::StatusOr<std::vector<Segment>> ParsePath(absl::string_view path,
                                               absl::string_view value) {
  std::vector<Segment> segments;
  if (path.empty()) {
    return absl::InvalidArgumentError(Where(path, value) + "empty path");
  }
  for (absl::string_view part : absl::StrSplit(path, '.')) {
    Segment s;
    const size_t open = part.find('[');
    if (open == absl::string_view::npos) {
      s.name = std::string(part);
    } else {
      s.name = std::string(part.substr(0, open));
      absl::string_view index = part.substr(open + 1);
      if (!absl::ConsumeSuffix(&index, "]")) {
        return absl::InvalidArgumentError(
            absl::StrCat(Where(path, value), "segment \"", part,
                         "\": expected name[N] or name[*]"));
      }
      if (index == "*") {
        s.index = kAll;
      } else if (!absl::SimpleAtoi(index, &s.index) || s.index < 0) {
        return absl::InvalidArgumentError(
            absl::StrCat(Where(path, value), "segment \"", part,
                         "\": index must be a number >= 0 or *"));
      }
    }
    if (s.name.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(Where(path, value), "empty field name in \"", part, "\""));
    }
    segments.push_back(std::move(s));
  }
  return segments;
}

std::string FieldNames(const Descriptor* d) {
  std::vector<std::string> names;
  for (int i = 0; i < d->field_count(); ++i) names.push_back(d->field(i)->name());
  return absl::StrJoin(names, ", ");
}

template <typename T>
bool ParseInteger(absl::string_view text, T* out) {
  if constexpr (sizeof(T) == 8) {
    return absl::SimpleAtoi(text, out);
  } else {
    int64_t wide;
    if (!absl::SimpleAtoi(text, &wide)) return false;
    if (wide < std::numeric_limits<T>::min() || wide > std::numeric_limits<T>::max()) {
      return false;
    }
    *out = static_cast<T>(wide);
    return true;
  }
}

// Sets field `f` of `m` (element `index` when repeated) from `text`.
absl::Status SetValue(Message* m, const FieldDescriptor* f, int index,
                      absl::string_view text, absl::string_view path,
                      absl::string_view value) {
  const Reflection* r = m->GetReflection();
  const bool rep = f->is_repeated();
  auto bad = [&](absl::string_view what) {
    return absl::InvalidArgumentError(absl::StrCat(
        Where(path, value), "not ", what, " (field ", f->full_name(), ")"));
  };
  const absl::string_view t = absl::StripAsciiWhitespace(text);
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32: {
      int32_t v;
      if (!ParseInteger(t, &v)) return bad("an int32");
      rep ? r->SetRepeatedInt32(m, f, index, v) : r->SetInt32(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_INT64: {
      int64_t v;
      if (!ParseInteger(t, &v)) return bad("an int64");
      rep ? r->SetRepeatedInt64(m, f, index, v) : r->SetInt64(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_UINT32: {
      uint32_t v;
      if (!ParseInteger(t, &v)) return bad("a uint32");
      rep ? r->SetRepeatedUInt32(m, f, index, v) : r->SetUInt32(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_UINT64: {
      uint64_t v;
      if (!absl::SimpleAtoi(t, &v)) return bad("a uint64");
      rep ? r->SetRepeatedUInt64(m, f, index, v) : r->SetUInt64(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      double v;
      if (!absl::SimpleAtod(t, &v)) return bad("a number");
      rep ? r->SetRepeatedDouble(m, f, index, v) : r->SetDouble(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_FLOAT: {
      float v;
      if (!absl::SimpleAtof(t, &v)) return bad("a number");
      rep ? r->SetRepeatedFloat(m, f, index, v) : r->SetFloat(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_BOOL: {
      bool v;
      if (t == "true" || t == "1") {
        v = true;
      } else if (t == "false" || t == "0") {
        v = false;
      } else {
        return bad("true or false");
      }
      rep ? r->SetRepeatedBool(m, f, index, v) : r->SetBool(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_ENUM: {
      const auto* ev = f->enum_type()->FindValueByName(std::string(t));
      int number;
      if (ev == nullptr && absl::SimpleAtoi(t, &number)) {
        ev = f->enum_type()->FindValueByNumber(number);
      }
      if (ev == nullptr) {
        std::vector<std::string> names;
        for (int i = 0; i < f->enum_type()->value_count(); ++i) {
          names.push_back(f->enum_type()->value(i)->name());
        }
        return bad(absl::StrCat("one of ", absl::StrJoin(names, ", ")));
      }
      rep ? r->SetRepeatedEnum(m, f, index, ev) : r->SetEnum(m, f, ev);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_STRING: {
      std::string v(t);
      if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') &&
          v.back() == v.front()) {
        v = v.substr(1, v.size() - 2);
      }
      rep ? r->SetRepeatedString(m, f, index, v) : r->SetString(m, f, v);
      return absl::OkStatus();
    }
    case FieldDescriptor::CPPTYPE_MESSAGE: {
      absl::string_view body = t;
      if (absl::ConsumePrefix(&body, "{")) {
        if (!absl::ConsumeSuffix(&body, "}")) return bad("a text message: unbalanced {");
      }
      std::unique_ptr<Message> part(
          (rep ? r->GetRepeatedMessage(*m, f, index) : r->GetMessage(*m, f)).New());
      google::protobuf::TextFormat::Parser parser;
      if (!parser.ParseFromString(std::string(body), part.get())) {
        return bad(absl::StrCat("a text ", f->message_type()->full_name()));
      }
      Message* target = rep ? r->MutableRepeatedMessage(m, f, index)
                            : r->MutableMessage(m, f);
      target->MergeFrom(*part);
      return absl::OkStatus();
    }
  }
  return bad("a supported type");
}

// Applies segments[i..] to `m`; `walked` is the path so far, for messages.
absl::Status Apply(Message* m, const std::vector<Segment>& segments, size_t i,
                   const std::string& walked, absl::string_view path,
                   absl::string_view value) {
  const Segment& s = segments[i];
  const Descriptor* d = m->GetDescriptor();
  const Reflection* r = m->GetReflection();
  const FieldDescriptor* f = d->FindFieldByName(s.name);
  const std::string here = walked.empty() ? s.name : walked + "." + s.name;
  if (f == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        Where(path, value), "no field \"", s.name, "\" in ", d->full_name(),
        " (at ", walked.empty() ? "the root" : walked, "; its fields: ",
        FieldNames(d), ")"));
  }
  const bool last = i + 1 == segments.size();
  if (!last && f->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
    return absl::InvalidArgumentError(absl::StrCat(
        Where(path, value), here, " is a ", f->type_name(), " in ", d->full_name(),
        ", not a message: nothing to address after it"));
  }
  if (const auto* oneof = f->real_containing_oneof()) {
    const FieldDescriptor* set = r->GetOneofFieldDescriptor(*m, oneof);
    if (set != nullptr && set != f && !last) {
      return absl::InvalidArgumentError(absl::StrCat(
          Where(path, value), walked.empty() ? "the root" : walked, " (",
          d->full_name(), ") sets \"", set->name(), "\" of oneof \"",
          oneof->name(), "\", not \"", s.name, "\""));
    }
  }
  if (!f->is_repeated()) {
    if (s.index != kNone) {
      return absl::InvalidArgumentError(absl::StrCat(
          Where(path, value), here, " in ", d->full_name(), " is not repeated: drop the [ ]"));
    }
    if (last) return SetValue(m, f, -1, value, path, value);
    return Apply(r->MutableMessage(m, f), segments, i + 1, here, path, value);
  }
  const int size = r->FieldSize(*m, f);
  if (s.index == kNone) {
    return absl::InvalidArgumentError(absl::StrCat(
        Where(path, value), here, " in ", d->full_name(), " is repeated (", size,
        " elements): address one as ", s.name, "[0] or all as ", s.name, "[*]"));
  }
  if (s.index >= size || (s.index == kAll && size == 0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        Where(path, value), "index ", s.index == kAll ? "*" : absl::StrCat(s.index),
        " past the end of ", here, " in ", d->full_name(), " (", size, " elements)"));
  }
  const int begin = s.index == kAll ? 0 : s.index;
  const int end = s.index == kAll ? size : s.index + 1;
  for (int k = begin; k < end; ++k) {
    const std::string element = absl::StrCat(here, "[", k, "]");
    absl::Status st =
        last ? SetValue(m, f, k, value, path, value)
             : Apply(r->MutableRepeatedMessage(m, f, k), segments, i + 1, element,
                     path, value);
    if (!st.ok()) return st;
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status SetFieldPath(Message* root, absl::string_view path,
                          absl::string_view value) {
  auto segments = ParsePath(path, value);
  if (!segments.ok()) return segments.status();
  return Apply(root, *segments, 0, "", path, value);
}

}  // namespace aio
