# The paper's network in the released code's variant: AFEM on every pass, clear ones included,
# and its FFT step an identity (the released code comments the amplitude filter out).
encoder: vitb
variant: released
