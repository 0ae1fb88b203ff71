# The paper's network (§III-A): Depth Anything V2 ViT-B, 3 GRU levels of 128, a 4-level
# correlation pyramid of radius 4, AFEM with the Fourier amplitude filter.
encoder: vitb
variant: paper
