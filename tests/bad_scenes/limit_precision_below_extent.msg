limit_precision_below_extent.xml:4: <parameters> attribute precision="1e-5": below the least precision 0.0001 m, 1e-09 × the scene's largest coordinate or size (100000 m)
