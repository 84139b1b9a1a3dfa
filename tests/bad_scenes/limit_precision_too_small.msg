limit_precision_too_small.xml:4: <parameters> attribute precision="1e-12": below the least precision 1e-06 m
