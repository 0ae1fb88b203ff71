#include "torch_save_with_python.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_support.h"

namespace rose::testing {

void torch_save_with_python(const model::StateDict& weights, const std::filesystem::path& path,
                            const std::string& prefix, bool as_training_checkpoint) {
  const std::filesystem::path work = path.string() + ".work";
  std::filesystem::create_directories(work);
  {
    // Tensors to a raw file plus a manifest the script reads: names, kinds, shapes.
    std::ofstream manifest(work / "tensors.txt");
    std::ofstream raw(work / "tensors.bin", std::ios::binary);
    for (const auto& [name, tensor] : weights) {
      const torch::Tensor values = tensor.to(torch::kFloat).contiguous();
      manifest << prefix << name << ' '
               << (tensor.scalar_type() == torch::kLong ? "long" : "float");
      for (const auto extent : tensor.sizes()) manifest << ' ' << extent;
      manifest << '\n';
      raw.write(static_cast<const char*>(values.data_ptr()),
                static_cast<std::streamsize>(values.numel() * sizeof(float)));
    }
  }
  const std::string script =
      "import collections, numpy as np, torch, sys\n"
      "work, out, wrap = sys.argv[1], sys.argv[2], sys.argv[3] == '1'\n"
      "raw = np.fromfile(work + '/tensors.bin', dtype=np.float32)\n"
      "state, at = collections.OrderedDict(), 0\n"
      "for line in open(work + '/tensors.txt'):\n"
      "    name, kind, *shape = line.split()\n"
      "    shape = [int(s) for s in shape]\n"
      "    n = int(np.prod(shape)) if shape else 1\n"
      "    t = torch.from_numpy(raw[at:at + n].copy()).view(shape)\n"
      "    state[name] = t.long() if kind == 'long' else t\n"
      "    at += n\n"
      "torch.save({'model': state, 'optimizer': {}, 'step': 5, 'epoch': 1} if wrap else state, "
      "out)\n";
  write_text(work / "save.py", script);
  const auto result =
      run_command("/usr/bin/python3 " + (work / "save.py").string() + " " + work.string() + " " +
                  path.string() + " " + (as_training_checkpoint ? "1" : "0"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::filesystem::remove_all(work);
}

}  // namespace rose::testing
