# The small network of small.yaml in the released code's variant: AFEM runs on every pass,
# clear ones included (so pre-training trains it), and its FFT step is an identity.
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
variant: released
