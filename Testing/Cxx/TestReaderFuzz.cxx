// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellSurfaceReader on mutated files (ReaderFuzzer.h), in-process: cases mutated from a
// small sphere in every format (OBJ, OFF, STL binary and ASCII, PLY binary and ASCII, VTP
// appended and ASCII, legacy VTK) and from models of Data/, with fixed seeds. No case may
// crash or throw; a case that fails must give an empty output and one error naming the file;
// a case that reads must give triangles with finite coordinates and valid point ids.
//   HEXSHELL_FUZZ_CASES=N   cases per seed file (default 400: several thousand in all)
//   HEXSHELL_FUZZ_SEED=S    the run's seed (default 18)
//   HEXSHELL_FUZZ_VERBOSE=1 print each case before reading it (the case file is left on
//                           disk, so that a crash names the input that caused it)
#include "HexShellTestUtilities.h"
#include "ReaderFuzzer.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
std::uint64_t envNumber(const char* name, std::uint64_t fallback)
{
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

}

int TestReaderFuzz(int, char*[])
{
  const std::uint64_t perSeed = envNumber("HEXSHELL_FUZZ_CASES", 400);
  const std::uint64_t runSeed = envNumber("HEXSHELL_FUZZ_SEED", 18);
  const bool verbose = envNumber("HEXSHELL_FUZZ_VERBOSE", 0) != 0;
  const std::string dir = outputDir();
  std::vector<FuzzSeed> seeds = sphereSeeds(dir);
  for (const char* model : { "eight.off", "pinched_tetrahedra.off", "bamboo_pen.obj" })
  {
    const std::string name(model);
    seeds.push_back({ name.substr(name.rfind('.')), readWholeFile(dataDir() + "/" + name), false });
  }
  Tally tally;
  bool ok = true;
  for (std::size_t s = 0; s < seeds.size(); ++s)
  {
    // The Data/ models are larger: fewer cases of them keep the run short.
    const std::uint64_t cases = s + 3 >= seeds.size() ? perSeed / 4 : perSeed;
    const std::string path = dir + "/TestReaderFuzz_case" + seeds[s].extension;
    for (std::uint64_t k = 0; k < cases; ++k)
    {
      const std::string label = "seed " + std::to_string(s) + " (" + seeds[s].extension + ") case " +
        std::to_string(k) + " of run " + std::to_string(runSeed);
      writeWholeFile(path, fuzzCase(seeds[s], runSeed, k));
      if (verbose)
      {
        std::cout << label << std::endl;
      }
      ok &= readCase(path, label, tally);
    }
  }
  std::cout << tally.cases << " cases over " << seeds.size() << " seed files: " << tally.read
            << " read, " << tally.refused << " refused with an error, " << tally.broken
            << " broken\n";
  ok &= check("several thousand cases", tally.cases >= 9 * static_cast<long long>(perSeed));
  ok &= check("no case broke an invariant", tally.broken == 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
