visibility_m: 200
heterogeneity: 0.5
