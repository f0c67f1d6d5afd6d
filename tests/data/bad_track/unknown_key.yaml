model: fryba_vertical
lamda_min: 1
