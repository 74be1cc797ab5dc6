# fuzz targets: see issue 2
