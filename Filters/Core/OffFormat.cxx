// SPDX-License-Identifier: BSD-3-Clause
#include "OffFormat.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>

namespace toon
{
namespace
{
/// A cursor over the text that skips blanks and comments and knows its line.
class Tokens
{
public:
  explicit Tokens(const std::string& text)
    : Begin(text.c_str())
    , Cursor(text.c_str())
    , End(text.c_str() + text.size())
  {
  }

  /// Skips blanks and comments; with `acrossLines` false it stops at the end of the line.
  void SkipBlanks(bool acrossLines = true)
  {
    while (this->Cursor < this->End)
    {
      const char c = *this->Cursor;
      if (c == '#')
      {
        while (this->Cursor < this->End && *this->Cursor != '\n')
        {
          ++this->Cursor;
        }
      }
      else if (c == '\n')
      {
        if (!acrossLines)
        {
          return;
        }
        ++this->Line;
        ++this->Cursor;
      }
      else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v')
      {
        ++this->Cursor;
      }
      else
      {
        return;
      }
    }
  }

  bool Word(std::string& word)
  {
    this->SkipBlanks();
    const char* start = this->Cursor;
    while (this->Cursor < this->End && !std::isspace(static_cast<unsigned char>(*this->Cursor)) &&
      *this->Cursor != '#')
    {
      ++this->Cursor;
    }
    word.assign(start, this->Cursor);
    return !word.empty();
  }

  bool Real(double& value)
  {
    std::string word;
    if (!this->Word(word))
    {
      return false;
    }
    char* last = nullptr;
    errno = 0;
    value = std::strtod(word.c_str(), &last);
    // Overflow to infinity is kept (the filters treat it as an invalid point).
    return last == word.c_str() + word.size();
  }

  bool Integer(std::int64_t& value)
  {
    std::string word;
    if (!this->Word(word))
    {
      return false;
    }
    char* last = nullptr;
    errno = 0;
    const long long parsed = std::strtoll(word.c_str(), &last, 10);
    value = static_cast<std::int64_t>(parsed);
    return errno == 0 && last == word.c_str() + word.size();
  }

  /// Drops the rest of the current line (face colours, vertex extras).
  void SkipLine()
  {
    while (this->Cursor < this->End && *this->Cursor != '\n')
    {
      ++this->Cursor;
    }
  }

  std::int64_t LineNumber() const { return this->Line; }
  std::int64_t Remaining() const { return this->End - this->Cursor; }

private:
  const char* Begin;
  const char* Cursor;
  const char* End;
  std::int64_t Line = 1;
};

bool Fail(std::string* error, const std::string& message, OffMesh& mesh)
{
  if (error)
  {
    *error = message;
  }
  mesh = OffMesh();
  return false;
}
}

bool ParseOff(const std::string& text, OffMesh& mesh, std::string* error)
{
  mesh = OffMesh();
  Tokens tokens(text);
  std::string header;
  if (!tokens.Word(header))
  {
    return Fail(error, "empty file", mesh);
  }
  // "OFF" may be followed on the same line by the counts ("OFF 8 6 0").
  const bool knownHeader = header == "OFF" || header == "COFF" || header == "NOFF" ||
    header == "CNOFF" || header == "NCOFF";
  if (!knownHeader)
  {
    return Fail(error, "not an OFF file (first word is '" + header.substr(0, 20) + "')", mesh);
  }
  std::int64_t vertices = 0;
  std::int64_t faces = 0;
  std::int64_t edges = 0;
  if (!tokens.Integer(vertices) || !tokens.Integer(faces) || !tokens.Integer(edges))
  {
    return Fail(error,
      "line " + std::to_string(tokens.LineNumber()) +
        ": expected the counts 'vertices faces edges'",
      mesh);
  }
  if (vertices < 0 || faces < 0)
  {
    return Fail(error, "negative vertex or face count in the header", mesh);
  }
  // Each vertex needs at least 6 bytes ("0 0 0\n"), each face at least 2 ("0\n").
  if (vertices > tokens.Remaining() / 6 || faces > tokens.Remaining() / 2)
  {
    return Fail(error,
      "the header promises " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
        " faces, more than the file can hold",
      mesh);
  }
  mesh.Points.resize(static_cast<std::size_t>(3 * vertices));
  for (std::int64_t v = 0; v < vertices; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!tokens.Real(mesh.Points[3 * v + k]))
      {
        return Fail(error,
          "line " + std::to_string(tokens.LineNumber()) + ": vertex " + std::to_string(v) +
            " needs three coordinates",
          mesh);
      }
    }
    tokens.SkipLine();
  }
  mesh.FaceOffsets.reserve(static_cast<std::size_t>(faces) + 1);
  mesh.FaceOffsets.push_back(0);
  for (std::int64_t f = 0; f < faces; ++f)
  {
    std::int64_t size = 0;
    if (!tokens.Integer(size) || size < 0 || size > tokens.Remaining())
    {
      return Fail(error,
        "line " + std::to_string(tokens.LineNumber()) + ": face " + std::to_string(f) +
          " has no valid vertex count",
        mesh);
    }
    for (std::int64_t k = 0; k < size; ++k)
    {
      std::int64_t index = 0;
      if (!tokens.Integer(index))
      {
        return Fail(error,
          "line " + std::to_string(tokens.LineNumber()) + ": face " + std::to_string(f) +
            " is missing vertex indices",
          mesh);
      }
      if (index < 0 || index >= vertices)
      {
        return Fail(error,
          "line " + std::to_string(tokens.LineNumber()) + ": face " + std::to_string(f) +
            " uses vertex " + std::to_string(index) + ", outside 0.." +
            std::to_string(vertices - 1),
          mesh);
      }
      mesh.FaceIndices.push_back(index);
    }
    mesh.FaceOffsets.push_back(static_cast<std::int64_t>(mesh.FaceIndices.size()));
    tokens.SkipLine();
  }
  return true;
}

}
