robot: not xml
