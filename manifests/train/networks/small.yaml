# A small RoSe for the built-in sample and the CPU: a 4-block ViT of width 32 in place of ViT-B,
# hidden size 32, 2 GRU levels, 3 correlation levels of radius 3. The CNN encoders, AFEM and the
# update rule are the paper's.
encoder: custom
embed_dim: 32
depth: 4
num_heads: 2
position_grid: 8
taps: [0, 1, 2, 3]
dpt_channels: [16, 16, 16, 16]
features: 32
hidden_dims: 32
n_gru_layers: 2
corr_levels: 3
corr_radius: 3
variant: paper
