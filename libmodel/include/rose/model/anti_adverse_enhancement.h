#pragma once

// RoSe's Anti-Adverse Feature Enhancement Module, AFEM (paper §III-A), on the matching features:
// the selective-kernel convolution (batch-norm and instance-norm branches), its output
// concatenated with the input, squeeze-and-excitation over the 2C channels, the Fourier
// amplitude filter, then 3x3 convolution to C, instance norm, ReLU and a last 3x3 convolution.
// Names follow the released code's AntiAdverseFEBlock (dnc_block_combined.SEMBlock.maxpool_conv.0,
// dnc_block_combined.channel_attention, fgm_block, conv_layer).

#include <torch/torch.h>

#include "rose/model/channel_attention.h"
#include "rose/model/fourier_amplitude_filter.h"
#include "rose/model/selective_kernel_conv.h"

namespace rose::model {

class AntiAdverseEnhancementImpl : public torch::nn::Module {
 public:
  // `filter_amplitude`: the paper's Fourier filter (true) or the released code's identity.
  AntiAdverseEnhancementImpl(int channels, bool filter_amplitude);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  SelectiveKernelConv selective_{nullptr};
  ChannelAttention channel_attention_{nullptr};
  FourierAmplitudeFilter fourier_{nullptr};
  torch::nn::Sequential conv_layer_{nullptr};
};
TORCH_MODULE(AntiAdverseEnhancement);

}  // namespace rose::model
