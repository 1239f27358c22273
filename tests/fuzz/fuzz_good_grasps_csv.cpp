// libFuzzer: a dataset <stem>_good_grasps.csv for a label with two objects.
#include "format.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fewgrasp::fuzz::writeScratch("good_grasps.csv", data, size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] {
    fewgrasp::dataset::ExampleData example;
    example.objects.resize(2);
    example.objects[0].object_id = "spatula_001";
    example.objects[1].object_id = "shuttlecock_001";
    std::vector<std::vector<int>> lines;
    fewgrasp::dataset::detail::readGoodGrasps(file, example, &lines);
  });
  return 0;
}
