model: fryba_vertical
lambda_min: 100
lambda_max: 1
