# a lone comma outside a flow collection: yaml-cpp 0.7 looped forever on it
,
