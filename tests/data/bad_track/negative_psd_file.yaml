model: table
parameters: {file: negative_psd.csv}
