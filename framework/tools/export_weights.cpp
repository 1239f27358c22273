// `fewgrasp-export-weights CHECKPOINT OUT`: the weights of a fewgrasp checkpoint (IGML or
// GR-ConvNet, final.pt or last.pt) as a torch.save file that Python's torch.load reads:
//     python3 -c "import torch; w = torch.load('igml_p.weights.pt'); print(w['names'][:3])"
// Layout: fewgrasp/learning/weight_export.h; tensor names and the forward pass: docs/igml.md.
// A program of its own because the `fewgrasp` program never links torch.
#include <cstring>
#include <iostream>

#include "fewgrasp/learning/weight_export.h"

int main(int argc, char** argv) {
  if (argc != 3 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::cerr << "usage: fewgrasp-export-weights CHECKPOINT OUT\n"
                 "Writes the weights of a fewgrasp checkpoint (optimiser state and running mean left out) with its\n"
                 "metadata as a pickled dict {format, metadata, names, tensors} that Python's torch.load reads.\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    using namespace fewgrasp::learning;
    const ExportedWeights w = exportableWeights(loadCheckpoint(argv[1]));
    writeExportedWeights(argv[2], w);
    std::int64_t numbers = 0;
    for (const auto& [name, t] : w.tensors) numbers += t.numel();
    std::cout << argv[2] << ": " << w.tensors.size() << " tensors, " << numbers << " numbers (format "
              << kWeightExportFormat << ")\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fewgrasp-export-weights: error: " << e.what() << "\n";
    return 1;
  }
}
