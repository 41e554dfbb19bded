// SPDX-License-Identifier: BSD-3-Clause
// Small glTF documents built in the tests, and the check that reading one
// fails with a single error naming the file.
#ifndef MiniBayGLTFTestFiles_h
#define MiniBayGLTFTestFiles_h

#include "MiniBayTestUtilities.h"

#include "vtkBase64Utilities.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkMiniBayGLTFModelReader.h"
#include "vtkNew.h"
#include "vtkTestErrorObserver.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace minibay_test
{
inline void WriteFile(const std::string& file, const std::string& bytes)
{
  std::ofstream(file, std::ios::binary) << bytes;
}

inline std::string Base64(const std::string& bytes)
{
  std::string out(bytes.size() * 4 / 3 + 8, '\0');
  const auto n = vtkBase64Utilities::Encode(reinterpret_cast<const unsigned char*>(bytes.data()),
    bytes.size(),
    reinterpret_cast<unsigned char*>(&out[0]));
  out.resize(n);
  return out;
}

inline std::string DataURI(const std::string& bytes)
{
  return "data:application/octet-stream;base64," + Base64(bytes);
}

inline std::string FloatBytes(const std::vector<float>& v)
{
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

/// The unit triangle's three vertices.
inline std::vector<float> Triangle()
{
  return { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
}

/**
 * A one-triangle glTF: `nodes` (JSON array text, node 0 drawn), `positions`
 * (9 floats) in a data URI buffer, and `extra` members appended to the top
 * level (",\"images\": [...]").
 */
inline std::string TriangleGLTF(const std::string& nodes = "[{ \"mesh\": 0 }]",
  const std::vector<float>& positions = Triangle(),
  const std::string& extra = "",
  const std::string& bufferURI = "")
{
  const std::string data = FloatBytes(positions);
  return "{ \"asset\": { \"version\": \"2.0\" }, \"scene\": 0, \"scenes\": [ { \"nodes\": [0] } ], "
         "\"nodes\": " +
    nodes +
    ", \"meshes\": [ { \"primitives\": [ { \"attributes\": { \"POSITION\": 0 } } ] } ], "
    "\"accessors\": [ { \"bufferView\": 0, \"componentType\": 5126, \"count\": " +
    std::to_string(positions.size() / 3) +
    ", \"type\": \"VEC3\" } ], \"bufferViews\": [ { \"buffer\": 0, \"byteLength\": " +
    std::to_string(data.size()) +
    " } ], \"buffers\": [ { \"byteLength\": " + std::to_string(data.size()) + ", \"uri\": \"" +
    (bufferURI.empty() ? DataURI(data) : bufferURI) + "\" } ]" + extra + " }";
}

/// Reading `file` fails, with an error naming the file and holding `expect`.
inline bool ReadFails(const std::string& file, const std::string& expect)
{
  vtkNew<vtkMiniBayGLTFModelReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  if (reader->GetExecutive()->Update())
  {
    std::cerr << file << ": expected the read to fail (" << expect << ")\n";
    return false;
  }
  const std::string msg = errors->GetErrorMessage();
  if (msg.find(file) == std::string::npos || msg.find(expect) == std::string::npos)
  {
    std::cerr << file << ": expected an error naming the file and '" << expect << "', got: " << msg
              << "\n";
    return false;
  }
  const auto at = msg.find(file);
  std::cout << "refused as expected: " << msg.substr(at, msg.find('\n', at) - at) << "\n";
  return true;
}

/// `gltf` written to `name` under the test folder fails with `expect`.
inline bool GLTFFails(const std::string& name, const std::string& gltf, const std::string& expect)
{
  const std::string file = Temp(name);
  WriteFile(file, gltf);
  return ReadFails(file, expect);
}

/// Reading `file` succeeds.
inline bool ReadSucceeds(const std::string& file)
{
  vtkNew<vtkMiniBayGLTFModelReader> reader;
  reader->SetFileName(file.c_str());
  if (!reader->GetExecutive()->Update())
  {
    std::cerr << file << ": expected the read to succeed\n";
    return false;
  }
  return true;
}
}

#endif
