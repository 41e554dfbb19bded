// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayMessage.h"

#include <algorithm>

namespace minibay
{
std::string PrintableLine(const std::string& text, std::size_t maxLength, char replacement)
{
  const std::size_t n = std::min(text.size(), maxLength);
  std::string out;
  out.reserve(n + 24);
  for (std::size_t i = 0; i < n; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 0x20 || c == 0x7f) ? replacement : static_cast<char>(c);
  }
  if (text.size() > maxLength)
  {
    out += "... (" + std::to_string(text.size()) + " bytes)";
  }
  return out;
}
}
