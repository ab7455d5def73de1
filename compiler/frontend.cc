// The front end driver.
#include "frontend.h"

#include <cctype>

#include "cpp_identifiers.h"
#include "infinity_check.h"
#include "lexer.h"
#include "normalize.h"
#include "parser.h"
#include "sema.h"

namespace tltl {

bool CompileSpec(const SourceFile& file, Diagnostics& diags, Model& model) {
  std::vector<Token> tokens = Tokenize(file, diags);
  SpecAst ast = Parse(tokens, diags);
  if (diags.at_limit() || ast.truncated) return false;
  bool ok = Analyze(file, ast, DefaultSpecName(file.name()), diags, model);
  if (!ok) return false;
  if (!Normalize(model, diags)) return false;
  WarnInfiniteFormulas(model, diags);
  return true;
}

std::string DefaultSpecName(std::string_view path) {
  std::size_t slash = path.find_last_of("/\\");
  std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
  std::size_t dot = base.rfind('.');
  if (dot != std::string_view::npos && dot > 0) base = base.substr(0, dot);
  std::string name;
  for (char c : base) {
    name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) name = "spec_" + name;
  for (std::size_t at; (at = name.find("__")) != std::string::npos;) name.erase(at, 1);
  if (name.back() == '_') name += "spec";
  if (IsCppKeyword(name) || name == "std") name += "_spec";
  return name;
}

}  // namespace tltl
