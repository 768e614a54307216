stairkit: 1
name: flat_small
description: Small test world; flat ground, the goal 1.5 m ahead.
map:
  resolution: 0.02
  extent:
  - -0.5
  - -0.6
  - 2.3
  - 0.6
  base: 0.0
patches:
- name: b
  rect:
    min:
    - 1
    - 0.3
    max:
    - 1.1
    - 0.4
  height: 0.1
start:
  left:
  - 0.0
  - 0.125
  - 0.0
  right:
  - 0.0
  - -0.125
  - 0.0
  support: right
goal:
  center:
  - 1.6
  - 0.0
  radius: 0.5
planner:
  criterion: steps
  budget: 1.0
  seed: 0
expect:
  plan:
    criterion: steps
    budget: 1.0
    seeds:
    - 0
    success_rate: 1.0
    max_cost: 15
  simulate:
    reaches_goal: true
    falls: false
events:
- at: 0.0
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.005
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.006
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.007
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.008
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.009000000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.01
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.011
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.012
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.013000000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.014
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.015
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.016
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.017
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.018000000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.019
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.02
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.021
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.022
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.023
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.024
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.025
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.026000000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.027
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.028
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.029
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.03
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.031
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.032
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.033
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.034
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.035
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.036000000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.037
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.038
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.039
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.04
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.041
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.042
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.043000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.044
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.045
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.046
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.047
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.048
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.049
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.05
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.051000000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.052000000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.053
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.054
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.055
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.056
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.057
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.058
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.059000000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.06
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.061
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.062
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.063
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.064
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.065
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.066
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.067
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.068
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.069
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.07
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.07100000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.07200000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.073
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.074
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.075
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.076
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.077
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.078
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.079
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.08
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.081
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.082
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.083
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.084
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.085
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.08600000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.08700000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.088
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.089
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.09
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.091
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.092
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.093
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.094
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.095
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.096
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.097
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.098
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.099
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.1
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.101
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.10200000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.10300000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.10400000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.105
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.106
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.107
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.108
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.109
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.11
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.111
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.112
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.113
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.114
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.115
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.116
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.117
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.11800000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.11900000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.12
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.121
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.122
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.123
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.124
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.125
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.126
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.127
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.128
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.129
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.13
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.131
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.132
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.133
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.134
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.135
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.136
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.137
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.138
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.139
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.14
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.14100000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.14200000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.14300000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.14400000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.145
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.146
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.147
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.148
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.149
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.15
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.151
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.152
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.153
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.154
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.155
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.156
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.157
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.158
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.159
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.16
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.161
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.162
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.163
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.164
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.165
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.166
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.167
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.168
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.169
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.17
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.171
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.17200000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.17300000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.17400000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.17500000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.176
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.177
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.178
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.179
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.18
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.181
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.182
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.183
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.184
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.185
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.186
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.187
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.188
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.189
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.19
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.191
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.192
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.193
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.194
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.195
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.196
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.197
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.198
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.199
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.2
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.201
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.202
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.203
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.20400000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.20500000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.20600000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.20700000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.20800000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.209
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.21
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.211
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.212
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.213
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.214
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.215
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.216
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.217
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.218
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.219
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.22
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.221
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.222
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.223
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.224
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.225
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.226
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.227
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.228
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.229
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.23
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.231
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.232
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.233
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.234
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.23500000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.23600000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.23700000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.23800000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.23900000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.24
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.241
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.242
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.243
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.244
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.245
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.246
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.247
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.248
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.249
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.25
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.251
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.252
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.253
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.254
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.255
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.256
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.257
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.258
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.259
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.26
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.261
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.262
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.263
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.264
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.265
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.266
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.267
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.268
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.269
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.27
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.271
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.272
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.273
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.274
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.275
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.276
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.277
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.278
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.279
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.281
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28200000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28300000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28400000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28500000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28600000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28700000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.28800000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.289
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.29
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.291
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.292
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.293
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.294
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.295
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.296
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.297
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.298
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.299
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.3
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.301
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.302
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.303
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.304
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.305
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.306
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.307
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.308
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.309
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.31
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.311
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.312
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.313
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.314
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.315
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.316
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.317
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.318
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.319
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.32
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.321
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.322
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.323
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.324
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.325
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.326
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.327
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.328
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.329
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.33
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.331
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.332
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.333
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.334
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.335
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.336
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.337
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.338
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.339
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.341
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.342
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.343
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34400000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34500000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34600000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34700000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34800000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.34900000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.35000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.35100000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.352
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.353
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.354
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.355
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.356
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.357
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.358
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.359
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.36
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.361
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.362
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.363
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.364
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.365
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.366
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.367
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.368
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.369
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.37
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.371
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.372
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.373
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.374
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.375
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.376
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.377
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.378
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.379
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.38
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.381
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.382
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.383
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.384
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.385
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.386
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.387
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.388
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.389
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.39
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.391
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.392
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.393
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.394
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.395
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.396
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.397
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.398
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.399
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.4
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.401
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.402
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.403
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.404
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.405
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.406
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.40700000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.40800000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.40900000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41100000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41200000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41300000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41400000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41500000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.41600000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.417
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.418
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.419
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.42
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.421
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.422
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.423
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.424
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.425
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.426
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.427
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.428
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.429
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.43
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.431
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.432
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.433
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.434
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.435
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.436
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.437
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.438
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.439
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.44
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.441
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.442
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.443
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.444
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.445
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.446
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.447
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.448
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.449
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.45
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.451
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.452
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.453
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.454
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.455
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.456
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.457
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.458
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.459
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.46
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.461
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.462
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.463
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.464
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.465
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.466
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.467
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.468
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.46900000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47100000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47200000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47300000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47400000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47500000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47600000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47700000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47800000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.47900000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.48
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.481
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.482
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.483
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.484
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.485
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.486
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.487
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.488
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.489
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.49
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.491
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.492
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.493
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.494
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.495
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.496
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.497
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.498
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.499
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.501
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.502
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.503
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.504
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.505
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.506
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.507
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.508
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.509
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.51
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.511
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.512
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.513
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.514
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.515
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.516
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.517
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.518
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.519
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.52
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.521
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.522
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.523
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.524
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.525
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.526
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.527
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.528
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.529
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.53
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.531
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.532
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.533
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.534
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.535
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.536
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.537
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.538
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.539
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.54
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.541
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.542
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.543
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.544
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.545
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.546
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.547
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.548
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.549
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.55
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.551
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.552
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.553
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.554
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.555
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.556
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.557
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.558
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.559
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.56
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.561
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.562
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5630000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5640000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5650000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5660000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5670000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5680000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5690000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5700000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5710000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5720000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5730000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5740000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5750000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.5760000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.577
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.578
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.579
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.58
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.581
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.582
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.583
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.584
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.585
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.586
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.587
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.588
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.589
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.59
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.591
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.592
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.593
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.594
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.595
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.596
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.597
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.598
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.599
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.601
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.602
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.603
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.604
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.605
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.606
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.607
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.608
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.609
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.61
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.611
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.612
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.613
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.614
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.615
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.616
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.617
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.618
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.619
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.62
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.621
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.622
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.623
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.624
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.625
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.626
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.627
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.628
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.629
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.63
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.631
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.632
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.633
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.634
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.635
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.636
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.637
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.638
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.639
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.64
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.641
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.642
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.643
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.644
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.645
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.646
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.647
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.648
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.649
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.65
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.651
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.652
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.653
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.654
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.655
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.656
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.657
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.658
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.659
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.66
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.661
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.662
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.663
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.664
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.665
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.666
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.667
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.668
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.669
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.67
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.671
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.672
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.673
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.674
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.675
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.676
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.677
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.678
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.679
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.68
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.681
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.682
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.683
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.684
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.685
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.686
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.687
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6880000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6890000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6900000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6910000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6920000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6930000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6940000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6950000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6960000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6970000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6980000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.6990000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.7000000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.7010000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.7020000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.7030000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.704
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.705
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.706
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.707
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.708
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.709
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.71
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.711
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.712
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.713
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.714
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.715
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.716
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.717
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.718
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.719
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.72
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.721
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.722
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.723
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.724
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.725
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.726
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.727
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.728
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.729
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.73
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.731
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.732
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.733
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.734
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.735
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.736
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.737
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.738
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.739
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.74
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.741
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.742
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.743
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.744
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.745
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.746
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.747
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.748
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.749
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.75
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.751
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.752
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.753
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.754
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.755
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.756
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.757
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.758
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.759
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.76
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.761
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.762
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.763
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.764
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.765
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.766
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.767
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.768
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.769
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.77
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.771
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.772
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.773
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.774
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.775
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.776
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.777
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.778
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.779
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.78
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.781
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.782
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.783
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.784
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.785
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.786
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.787
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.788
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.789
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.79
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.791
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.792
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.793
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.794
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.795
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.796
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.797
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.798
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.799
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.801
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.802
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.803
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.804
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.805
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.806
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.807
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.808
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.809
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.81
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.811
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.812
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8130000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8140000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8150000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8160000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8170000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8180000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8190000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8200000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8210000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8220000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8230000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8240000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8250000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8260000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8270000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8280000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8290000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8300000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8310000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.8320000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.833
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.834
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.835
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.836
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.837
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.838
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.839
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.84
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.841
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.842
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.843
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.844
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.845
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.846
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.847
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.848
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.849
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.85
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.851
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.852
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.853
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.854
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.855
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.856
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.857
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.858
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.859
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.86
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.861
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.862
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.863
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.864
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.865
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.866
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.867
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.868
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.869
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.87
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.871
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.872
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.873
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.874
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.875
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.876
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.877
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.878
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.879
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.88
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.881
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.882
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.883
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.884
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.885
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.886
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.887
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.888
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.889
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.89
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.891
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.892
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.893
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.894
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.895
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.896
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.897
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.898
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.899
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.901
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.902
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.903
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.904
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.905
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.906
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.907
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.908
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.909
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.91
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.911
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.912
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.913
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.914
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.915
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.916
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.917
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.918
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.919
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.92
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.921
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.922
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.923
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.924
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.925
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.926
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.927
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.928
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.929
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.93
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.931
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.932
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.933
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.934
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.935
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.936
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.937
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9380000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9390000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9400000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9410000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9420000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9430000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9440000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9450000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9460000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9470000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9480000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9490000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9500000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9510000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9520000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9530000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9540000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9550000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9560000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9570000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9580000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.9590000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.96
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.961
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.962
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.963
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.964
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.965
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.966
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.967
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.968
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.969
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.97
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.971
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.972
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.973
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.974
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.975
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.976
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.977
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.978
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.979
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.98
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.981
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.982
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.983
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.984
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.985
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.986
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.987
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.988
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.989
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.99
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.991
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.992
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.993
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.994
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.995
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.996
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.997
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.998
  move: b
  by:
  - 0.0
  - 0.0
- at: 0.999
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0010000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.002
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0030000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.004
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0050000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.006
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0070000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.008
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0090000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.01
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0110000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.012
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0130000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.014
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0150000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.016
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0170000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.018
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0190000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.02
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0210000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.022
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.0230000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.024
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.025
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.026
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.027
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.028
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.029
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.03
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.031
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.032
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.033
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.034
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.035
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.036
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.037
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.038
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.039
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.04
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.041
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.042
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.043
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.044
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.045
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.046
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.047
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.048
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.049
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.05
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.051
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.052
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.053
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.054
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.055
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.056
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.057
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.058
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.059
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.06
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.061
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.062
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.063
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.064
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.065
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.066
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.067
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.068
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.069
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.07
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.071
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.072
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.073
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.074
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.075
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.076
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.077
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.078
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.079
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.08
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.081
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.082
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.083
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.084
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.085
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.086
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.087
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.088
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.089
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.09
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.091
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.092
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.093
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.094
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.095
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.096
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.097
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.098
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.099
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.101
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.102
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.103
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.104
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.105
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.106
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.107
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.108
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.109
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.11
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.111
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.112
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.113
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.114
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.115
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.116
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.117
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.118
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.119
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.12
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.121
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.122
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.123
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.124
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.125
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1260000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.127
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1280000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.129
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1300000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.131
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1320000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.133
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1340000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.135
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1360000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.137
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1380000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.139
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1400000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.141
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1420000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.143
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1440000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.145
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1460000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.147
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1480000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.149
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1500000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.151
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.1520000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.153
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.154
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.155
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.156
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.157
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.158
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.159
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.16
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.161
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.162
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.163
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.164
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.165
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.166
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.167
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.168
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.169
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.17
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.171
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.172
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.173
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.174
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.175
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.176
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.177
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.178
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.179
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.18
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.181
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.182
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.183
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.184
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.185
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.186
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.187
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.188
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.189
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.19
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.191
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.192
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.193
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.194
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.195
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.196
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.197
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.198
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.199
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.201
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.202
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.203
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.204
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.205
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.206
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.207
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.208
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.209
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.21
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.211
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.212
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.213
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.214
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.215
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.216
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.217
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.218
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.219
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.22
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.221
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.222
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.223
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.224
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.225
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.226
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.227
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.228
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.229
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.23
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.231
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.232
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.233
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.234
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.235
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.236
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.237
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.238
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.239
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.24
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.241
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.242
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.243
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.244
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.245
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.246
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.247
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.248
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.249
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.25
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2510000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.252
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2530000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.254
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2550000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.256
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2570000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.258
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2590000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.26
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2610000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.262
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2630000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.264
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2650000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.266
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2670000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.268
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2690000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.27
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2710000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.272
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2730000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.274
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2750000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.276
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2770000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.278
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.2790000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.28
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.281
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.282
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.283
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.284
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.285
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.286
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.287
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.288
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.289
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.29
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.291
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.292
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.293
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.294
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.295
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.296
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.297
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.298
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.299
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.301
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.302
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.303
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.304
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.305
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.306
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.307
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.308
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.309
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.31
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.311
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.312
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.313
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.314
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.315
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.316
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.317
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.318
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.319
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.32
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.321
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.322
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.323
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.324
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.325
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.326
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.327
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.328
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.329
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.33
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.331
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.332
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.333
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.334
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.335
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.336
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.337
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.338
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.339
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.34
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.341
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.342
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.343
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.344
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.345
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.346
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.347
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.348
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.349
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.35
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.351
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.352
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.353
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.354
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.355
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.356
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.357
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.358
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.359
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.36
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.361
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.362
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.363
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.364
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.365
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.366
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.367
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.368
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.369
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.37
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.371
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.372
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.373
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.374
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.375
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3760000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.377
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3780000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.379
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3800000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.381
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3820000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.383
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3840000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.385
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3860000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.387
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3880000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.389
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3900000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.391
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3920000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.393
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3940000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.395
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3960000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.397
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.3980000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.399
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.4000000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.401
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.4020000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.403
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.4040000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.405
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.4060000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.407
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.408
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.409
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.41
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.411
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.412
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.413
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.414
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.415
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.416
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.417
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.418
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.419
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.42
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.421
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.422
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.423
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.424
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.425
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.426
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.427
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.428
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.429
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.43
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.431
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.432
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.433
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.434
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.435
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.436
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.437
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.438
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.439
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.44
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.441
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.442
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.443
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.444
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.445
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.446
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.447
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.448
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.449
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.45
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.451
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.452
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.453
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.454
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.455
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.456
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.457
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.458
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.459
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.46
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.461
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.462
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.463
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.464
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.465
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.466
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.467
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.468
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.469
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.47
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.471
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.472
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.473
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.474
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.475
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.476
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.477
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.478
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.479
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.48
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.481
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.482
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.483
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.484
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.485
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.486
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.487
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.488
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.489
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.49
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.491
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.492
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.493
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.494
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.495
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.496
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.497
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.498
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.499
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5010000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.502
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5030000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.504
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5050000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.506
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5070000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.508
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5090000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.51
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5110000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.512
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5130000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.514
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5150000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.516
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5170000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.518
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5190000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.52
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5210000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.522
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5230000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.524
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5250000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.526
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5270000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.528
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5290000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.53
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5310000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.532
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5330000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.534
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.5350000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.536
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.537
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.538
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.539
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.54
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.541
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.542
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.543
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.544
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.545
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.546
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.547
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.548
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.549
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.55
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.551
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.552
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.553
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.554
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.555
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.556
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.557
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.558
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.559
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.56
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.561
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.562
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.563
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.564
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.565
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.566
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.567
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.568
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.569
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.57
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.571
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.572
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.573
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.574
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.575
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.576
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.577
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.578
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.579
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.58
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.581
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.582
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.583
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.584
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.585
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.586
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.587
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.588
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.589
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.59
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.591
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.592
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.593
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.594
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.595
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.596
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.597
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.598
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.599
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.601
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.602
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.603
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.604
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.605
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.606
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.607
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.608
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.609
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.61
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.611
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.612
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.613
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.614
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.615
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.616
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.617
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.618
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.619
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.62
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.621
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.622
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.623
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.624
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.625
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6260000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.627
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6280000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.629
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6300000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.631
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6320000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.633
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6340000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.635
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6360000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.637
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6380000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.639
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6400000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.641
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6420000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.643
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6440000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.645
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6460000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.647
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6480000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.649
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6500000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.651
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6520000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.653
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6540000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.655
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6560000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.657
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6580000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.659
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6600000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.661
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6620000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.663
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.6640000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.665
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.666
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.667
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.668
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.669
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.67
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.671
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.672
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.673
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.674
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.675
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.676
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.677
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.678
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.679
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.68
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.681
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.682
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.683
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.684
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.685
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.686
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.687
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.688
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.689
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.69
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.691
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.692
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.693
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.694
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.695
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.696
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.697
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.698
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.699
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.701
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.702
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.703
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.704
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.705
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.706
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.707
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.708
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.709
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.71
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.711
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.712
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.713
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.714
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.715
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.716
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.717
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.718
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.719
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.72
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.721
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.722
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.723
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.724
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.725
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.726
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.727
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.728
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.729
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.73
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.731
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.732
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.733
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.734
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.735
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.736
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.737
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.738
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.739
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.74
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.741
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.742
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.743
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.744
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.745
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.746
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.747
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.748
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.749
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.75
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7510000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.752
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7530000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.754
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7550000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.756
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7570000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.758
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7590000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.76
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7610000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.762
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7630000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.764
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7650000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.766
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7670000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.768
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7690000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.77
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7710000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.772
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7730000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.774
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7750000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.776
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7770000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.778
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7790000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.78
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7810000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.782
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7830000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.784
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7850000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.786
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7870000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.788
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7890000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.79
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.7910000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.792
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.793
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.794
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.795
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.796
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.797
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.798
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.799
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.801
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.802
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.803
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.804
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.805
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.806
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.807
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.808
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.809
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.81
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.811
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.812
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.813
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.814
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.815
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.816
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.817
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.818
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.819
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.82
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.821
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.822
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.823
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.824
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.825
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.826
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.827
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.828
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.829
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.83
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.831
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.832
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.833
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.834
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.835
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.836
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.837
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.838
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.839
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.84
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.841
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.842
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.843
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.844
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.845
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.846
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.847
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.848
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.849
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.85
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.851
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.852
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.853
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.854
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.855
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.856
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.857
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.858
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.859
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.86
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.861
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.862
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.863
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.864
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.865
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.866
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.867
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.868
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.869
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.87
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.871
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.872
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.873
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.874
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.875
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8760000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.877
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8780000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.879
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8800000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.881
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8820000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.883
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8840000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.885
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8860000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.887
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8880000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.889
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8900000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.891
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8920000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.893
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8940000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.895
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8960000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.897
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.8980000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.899
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9000000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.901
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9020000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.903
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9040000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.905
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9060000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.907
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9080000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.909
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9100000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.911
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9120000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.913
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9140000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.915
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9160000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.917
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.9180000000000001
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.919
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.92
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.921
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.922
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.923
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.924
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.925
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.926
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.927
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.928
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.929
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.93
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.931
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.932
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.933
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.934
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.935
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.936
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.937
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.938
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.939
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.94
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.941
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.942
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.943
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.944
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.945
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.946
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.947
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.948
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.949
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.95
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.951
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.952
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.953
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.954
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.955
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.956
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.957
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.958
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.959
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.96
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.961
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.962
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.963
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.964
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.965
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.966
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.967
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.968
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.969
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.97
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.971
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.972
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.973
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.974
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.975
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.976
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.977
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.978
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.979
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.98
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.981
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.982
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.983
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.984
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.985
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.986
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.987
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.988
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.989
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.99
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.991
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.992
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.993
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.994
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.995
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.996
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.997
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.998
  move: b
  by:
  - 0.0
  - 0.0
- at: 1.999
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.001
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0020000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.004
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.005
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0060000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.007
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.008
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.009
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0100000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.011
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.012
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.013
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0140000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.015
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.016
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.017
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0180000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.019
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.02
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.021
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0220000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.023
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.024
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.025
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0260000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.027
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.028
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.029
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0300000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.031
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.032
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.033
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0340000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.035
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.036
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.037
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0380000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.039
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.04
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.041
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0420000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.043
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.044
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.045
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.0460000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.047
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.048
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.049
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.05
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.051
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.052
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.053
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.054
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.055
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.056
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.057
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.058
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.059
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.06
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.061
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.062
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.063
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.064
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.065
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.066
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.067
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.068
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.069
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.07
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.071
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.072
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.073
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.074
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.075
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.076
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.077
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.078
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.079
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.08
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.081
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.082
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.083
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.084
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.085
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.086
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.087
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.088
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.089
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.09
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.091
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.092
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.093
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.094
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.095
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.096
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.097
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.098
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.099
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.101
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.102
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.103
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.104
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.105
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.106
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.107
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.108
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.109
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.11
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.111
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.112
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.113
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.114
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.115
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.116
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.117
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.118
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.119
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.12
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.121
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.122
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.123
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.124
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.125
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.126
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1270000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.128
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.129
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.13
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1310000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.132
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.133
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.134
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1350000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.136
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.137
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.138
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1390000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.14
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.141
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.142
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1430000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.144
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.145
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.146
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1470000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.148
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.149
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.15
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1510000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.152
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.153
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.154
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1550000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.156
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.157
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.158
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1590000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.16
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.161
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.162
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1630000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.164
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.165
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.166
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1670000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.168
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.169
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.17
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1710000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.172
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.173
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.174
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.1750000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.176
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.177
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.178
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.179
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.18
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.181
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.182
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.183
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.184
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.185
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.186
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.187
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.188
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.189
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.19
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.191
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.192
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.193
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.194
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.195
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.196
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.197
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.198
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.199
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.201
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.202
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.203
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.204
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.205
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.206
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.207
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.208
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.209
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.21
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.211
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.212
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.213
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.214
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.215
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.216
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.217
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.218
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.219
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.22
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.221
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.222
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.223
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.224
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.225
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.226
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.227
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.228
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.229
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.23
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.231
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.232
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.233
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.234
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.235
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.236
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.237
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.238
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.239
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.24
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.241
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.242
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.243
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.244
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.245
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.246
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.247
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.248
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.249
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.25
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.251
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2520000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.253
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.254
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.255
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2560000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.257
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.258
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.259
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2600000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.261
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.262
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.263
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2640000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.265
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.266
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.267
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2680000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.269
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.27
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.271
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2720000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.273
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.274
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.275
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2760000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.277
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.278
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.279
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2800000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.281
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.282
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.283
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2840000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.285
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.286
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.287
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2880000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.289
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.29
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.291
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2920000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.293
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.294
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.295
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.2960000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.297
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.298
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.299
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.301
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.302
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.303
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3040000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.305
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.306
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.307
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.308
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.309
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.31
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.311
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.312
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.313
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.314
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.315
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.316
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.317
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.318
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.319
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.32
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.321
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.322
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.323
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.324
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.325
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.326
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.327
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.328
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.329
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.33
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.331
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.332
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.333
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.334
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.335
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.336
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.337
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.338
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.339
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.34
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.341
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.342
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.343
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.344
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.345
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.346
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.347
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.348
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.349
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.35
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.351
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.352
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.353
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.354
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.355
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.356
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.357
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.358
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.359
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.36
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.361
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.362
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.363
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.364
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.365
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.366
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.367
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.368
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.369
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.37
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.371
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.372
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.373
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.374
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.375
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.376
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3770000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.378
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.379
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.38
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3810000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.382
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.383
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.384
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3850000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.386
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.387
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.388
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3890000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.39
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.391
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.392
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3930000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.394
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.395
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.396
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.3970000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.398
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.399
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4010000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.402
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.403
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.404
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4050000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.406
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.407
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.408
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4090000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.41
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.411
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.412
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4130000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.414
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.415
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.416
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4170000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.418
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.419
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.42
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4210000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.422
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.423
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.424
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4250000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.426
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.427
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.428
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.4290000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.43
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.431
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.432
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.433
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.434
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.435
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.436
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.437
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.438
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.439
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.44
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.441
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.442
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.443
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.444
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.445
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.446
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.447
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.448
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.449
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.45
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.451
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.452
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.453
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.454
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.455
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.456
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.457
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.458
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.459
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.46
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.461
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.462
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.463
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.464
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.465
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.466
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.467
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.468
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.469
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.47
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.471
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.472
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.473
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.474
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.475
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.476
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.477
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.478
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.479
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.48
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.481
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.482
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.483
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.484
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.485
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.486
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.487
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.488
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.489
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.49
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.491
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.492
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.493
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.494
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.495
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.496
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.497
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.498
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.499
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.501
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5020000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.503
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.504
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.505
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5060000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.507
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.508
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.509
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5100000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.511
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.512
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.513
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5140000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.515
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.516
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.517
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5180000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.519
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.52
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.521
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5220000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.523
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.524
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.525
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5260000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.527
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.528
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.529
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5300000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.531
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.532
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.533
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5340000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.535
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.536
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.537
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5380000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.539
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.54
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.541
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5420000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.543
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.544
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.545
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5460000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.547
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.548
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.549
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5500000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.551
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.552
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.553
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5540000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.555
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.556
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.557
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.5580000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.559
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.56
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.561
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.562
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.563
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.564
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.565
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.566
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.567
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.568
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.569
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.57
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.571
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.572
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.573
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.574
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.575
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.576
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.577
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.578
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.579
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.58
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.581
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.582
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.583
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.584
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.585
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.586
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.587
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.588
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.589
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.59
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.591
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.592
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.593
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.594
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.595
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.596
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.597
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.598
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.599
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.601
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.602
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.603
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.604
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.605
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.606
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.607
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.608
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.609
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.61
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.611
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.612
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.613
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.614
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.615
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.616
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.617
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.618
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.619
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.62
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.621
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.622
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.623
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.624
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.625
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.626
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6270000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.628
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.629
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.63
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6310000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.632
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.633
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.634
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6350000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.636
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.637
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.638
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6390000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.64
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.641
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.642
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6430000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.644
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.645
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.646
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6470000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.648
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.649
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.65
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6510000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.652
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.653
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.654
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6550000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.656
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.657
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.658
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6590000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.66
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.661
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.662
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6630000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.664
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.665
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.666
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6670000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.668
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.669
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.67
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6710000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.672
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.673
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.674
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6750000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.676
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.677
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.678
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6790000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.68
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.681
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.682
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6830000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.684
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.685
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.686
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.6870000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.688
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.689
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.69
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.691
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.692
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.693
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.694
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.695
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.696
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.697
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.698
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.699
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.701
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.702
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.703
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.704
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.705
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.706
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.707
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.708
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.709
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.71
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.711
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.712
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.713
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.714
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.715
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.716
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.717
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.718
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.719
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.72
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.721
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.722
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.723
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.724
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.725
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.726
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.727
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.728
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.729
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.73
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.731
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.732
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.733
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.734
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.735
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.736
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.737
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.738
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.739
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.74
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.741
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.742
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.743
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.744
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.745
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.746
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.747
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.748
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.749
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.75
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.751
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7520000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.753
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.754
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.755
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7560000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.757
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.758
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.759
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7600000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.761
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.762
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.763
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7640000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.765
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.766
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.767
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7680000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.769
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.77
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.771
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7720000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.773
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.774
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.775
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7760000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.777
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.778
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.779
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7800000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.781
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.782
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.783
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7840000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.785
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.786
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.787
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7880000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.789
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.79
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.791
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7920000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.793
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.794
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.795
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.7960000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.797
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.798
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.799
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.801
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.802
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.803
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8040000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.805
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.806
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.807
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8080000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.809
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.81
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.811
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8120000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.813
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.814
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.815
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.816
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.817
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.818
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.819
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.82
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.821
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.822
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.823
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.824
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.825
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.826
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.827
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.828
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.829
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.83
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.831
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.832
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.833
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.834
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.835
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.836
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.837
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.838
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.839
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.84
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.841
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.842
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.843
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.844
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.845
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.846
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.847
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.848
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.849
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.85
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.851
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.852
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.853
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.854
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.855
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.856
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.857
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.858
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.859
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.86
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.861
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.862
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.863
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.864
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.865
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.866
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.867
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.868
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.869
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.87
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.871
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.872
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.873
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.874
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.875
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.876
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8770000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.878
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.879
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.88
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8810000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.882
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.883
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.884
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8850000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.886
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.887
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.888
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8890000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.89
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.891
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.892
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8930000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.894
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.895
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.896
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.8970000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.898
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.899
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9010000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.902
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.903
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.904
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9050000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.906
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.907
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.908
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9090000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.91
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.911
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.912
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9130000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.914
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.915
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.916
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9170000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.918
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.919
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.92
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9210000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.922
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.923
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.924
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9250000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.926
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.927
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.928
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9290000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.93
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.931
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.932
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9330000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.934
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.935
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.936
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9370000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.938
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.939
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.94
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.9410000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.942
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.943
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.944
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.945
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.946
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.947
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.948
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.949
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.95
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.951
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.952
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.953
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.954
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.955
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.956
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.957
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.958
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.959
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.96
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.961
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.962
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.963
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.964
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.965
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.966
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.967
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.968
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.969
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.97
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.971
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.972
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.973
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.974
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.975
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.976
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.977
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.978
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.979
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.98
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.981
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.982
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.983
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.984
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.985
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.986
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.987
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.988
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.989
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.99
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.991
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.992
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.993
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.994
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.995
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.996
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.997
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.998
  move: b
  by:
  - 0.0
  - 0.0
- at: 2.999
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.001
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0020000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.004
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.005
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0060000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.007
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.008
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.009
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0100000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.011
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.012
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.013
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0140000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.015
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.016
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.017
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0180000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.019
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.02
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.021
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0220000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.023
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.024
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.025
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0260000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.027
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.028
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.029
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0300000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.031
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.032
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.033
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0340000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.035
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.036
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.037
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0380000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.039
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.04
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.041
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0420000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.043
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.044
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.045
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0460000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.047
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.048
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.049
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0500000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.051
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.052
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.053
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0540000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.055
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.056
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.057
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0580000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.059
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.06
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.061
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0620000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.063
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.064
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.065
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0660000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.067
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.068
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.069
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.0700000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.071
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.072
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.073
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.074
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.075
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.076
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.077
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.078
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.079
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.08
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.081
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.082
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.083
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.084
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.085
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.086
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.087
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.088
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.089
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.09
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.091
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.092
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.093
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.094
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.095
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.096
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.097
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.098
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.099
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.101
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.102
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.103
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.104
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.105
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.106
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.107
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.108
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.109
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.11
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.111
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.112
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.113
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.114
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.115
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.116
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.117
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.118
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.119
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.12
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.121
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.122
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.123
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.124
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.125
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.126
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1270000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.128
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.129
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.13
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1310000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.132
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.133
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.134
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1350000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.136
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.137
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.138
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1390000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.14
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.141
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.142
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1430000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.144
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.145
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.146
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1470000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.148
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.149
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.15
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1510000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.152
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.153
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.154
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1550000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.156
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.157
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.158
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1590000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.16
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.161
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.162
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1630000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.164
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.165
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.166
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1670000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.168
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.169
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.17
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1710000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.172
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.173
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.174
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1750000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.176
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.177
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.178
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1790000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.18
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.181
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.182
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1830000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.184
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.185
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.186
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1870000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.188
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.189
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.19
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1910000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.192
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.193
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.194
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1950000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.196
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.197
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.198
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.1990000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.201
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.202
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.203
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.204
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.205
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.206
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.207
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.208
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.209
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.21
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.211
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.212
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.213
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.214
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.215
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.216
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.217
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.218
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.219
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.22
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.221
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.222
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.223
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.224
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.225
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.226
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.227
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.228
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.229
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.23
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.231
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.232
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.233
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.234
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.235
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.236
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.237
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.238
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.239
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.24
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.241
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.242
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.243
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.244
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.245
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.246
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.247
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.248
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.249
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.25
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.251
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2520000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.253
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.254
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.255
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2560000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.257
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.258
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.259
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2600000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.261
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.262
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.263
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2640000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.265
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.266
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.267
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2680000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.269
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.27
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.271
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2720000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.273
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.274
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.275
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2760000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.277
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.278
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.279
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2800000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.281
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.282
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.283
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2840000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.285
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.286
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.287
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2880000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.289
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.29
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.291
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2920000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.293
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.294
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.295
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.2960000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.297
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.298
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.299
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.301
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.302
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.303
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3040000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.305
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.306
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.307
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3080000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.309
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.31
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.311
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3120000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.313
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.314
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.315
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3160000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.317
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.318
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.319
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3200000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.321
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.322
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.323
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3240000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.325
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.326
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.327
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3280000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.329
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.33
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.331
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.332
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.333
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.334
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.335
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.336
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.337
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.338
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.339
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.34
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.341
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.342
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.343
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.344
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.345
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.346
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.347
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.348
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.349
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.35
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.351
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.352
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.353
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.354
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.355
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.356
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.357
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.358
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.359
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.36
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.361
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.362
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.363
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.364
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.365
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.366
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.367
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.368
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.369
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.37
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.371
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.372
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.373
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.374
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.375
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.376
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3770000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.378
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.379
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.38
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3810000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.382
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.383
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.384
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3850000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.386
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.387
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.388
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3890000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.39
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.391
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.392
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3930000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.394
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.395
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.396
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.3970000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.398
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.399
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4010000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.402
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.403
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.404
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4050000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.406
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.407
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.408
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4090000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.41
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.411
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.412
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4130000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.414
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.415
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.416
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4170000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.418
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.419
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.42
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4210000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.422
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.423
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.424
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4250000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.426
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.427
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.428
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4290000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.43
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.431
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.432
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4330000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.434
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.435
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.436
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4370000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.438
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.439
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.44
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4410000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.442
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.443
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.444
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4450000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.446
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.447
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.448
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4490000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.45
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.451
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.452
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.4530000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.454
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.455
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.456
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.457
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.458
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.459
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.46
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.461
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.462
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.463
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.464
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.465
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.466
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.467
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.468
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.469
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.47
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.471
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.472
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.473
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.474
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.475
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.476
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.477
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.478
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.479
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.48
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.481
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.482
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.483
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.484
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.485
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.486
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.487
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.488
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.489
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.49
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.491
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.492
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.493
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.494
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.495
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.496
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.497
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.498
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.499
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.501
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5020000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.503
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.504
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.505
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5060000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.507
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.508
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.509
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5100000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.511
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.512
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.513
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5140000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.515
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.516
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.517
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5180000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.519
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.52
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.521
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5220000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.523
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.524
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.525
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5260000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.527
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.528
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.529
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5300000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.531
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.532
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.533
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5340000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.535
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.536
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.537
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5380000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.539
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.54
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.541
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5420000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.543
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.544
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.545
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5460000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.547
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.548
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.549
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5500000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.551
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.552
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.553
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5540000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.555
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.556
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.557
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5580000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.559
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.56
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.561
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5620000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.563
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.564
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.565
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5660000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.567
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.568
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.569
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5700000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.571
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.572
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.573
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5740000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.575
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.576
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.577
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5780000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.579
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.58
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.581
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.5820000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.583
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.584
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.585
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.586
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.587
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.588
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.589
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.59
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.591
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.592
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.593
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.594
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.595
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.596
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.597
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.598
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.599
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.601
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.602
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.603
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.604
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.605
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.606
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.607
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.608
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.609
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.61
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.611
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.612
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.613
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.614
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.615
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.616
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.617
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.618
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.619
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.62
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.621
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.622
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.623
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.624
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.625
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.626
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6270000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.628
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.629
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.63
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6310000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.632
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.633
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.634
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6350000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.636
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.637
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.638
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6390000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.64
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.641
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.642
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6430000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.644
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.645
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.646
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6470000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.648
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.649
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.65
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6510000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.652
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.653
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.654
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6550000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.656
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.657
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.658
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6590000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.66
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.661
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.662
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6630000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.664
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.665
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.666
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6670000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.668
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.669
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.67
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6710000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.672
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.673
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.674
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6750000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.676
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.677
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.678
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6790000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.68
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.681
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.682
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6830000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.684
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.685
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.686
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6870000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.688
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.689
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.69
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6910000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.692
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.693
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.694
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6950000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.696
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.697
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.698
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.6990000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.701
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.702
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7030000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.704
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.705
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.706
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7070000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.708
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.709
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.71
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7110000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.712
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.713
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.714
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.715
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.716
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.717
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.718
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.719
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.72
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.721
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.722
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.723
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.724
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.725
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.726
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.727
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.728
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.729
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.73
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.731
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.732
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.733
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.734
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.735
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.736
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.737
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.738
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.739
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.74
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.741
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.742
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.743
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.744
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.745
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.746
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.747
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.748
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.749
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.75
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.751
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7520000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.753
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.754
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.755
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7560000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.757
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.758
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.759
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7600000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.761
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.762
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.763
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7640000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.765
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.766
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.767
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7680000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.769
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.77
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.771
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7720000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.773
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.774
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.775
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7760000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.777
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.778
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.779
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7800000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.781
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.782
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.783
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7840000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.785
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.786
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.787
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7880000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.789
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.79
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.791
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7920000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.793
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.794
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.795
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.7960000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.797
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.798
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.799
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8000000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.801
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.802
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.803
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8040000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.805
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.806
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.807
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8080000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.809
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.81
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.811
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8120000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.813
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.814
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.815
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8160000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.817
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.818
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.819
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8200000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.821
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.822
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.823
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8240000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.825
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.826
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.827
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8280000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.829
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.83
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.831
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8320000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.833
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.834
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.835
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8360000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.837
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.838
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.839
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.84
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.841
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.842
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.843
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.844
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.845
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.846
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.847
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.848
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.849
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.85
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.851
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.852
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.853
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.854
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.855
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.856
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.857
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.858
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.859
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.86
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.861
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.862
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.863
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.864
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.865
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.866
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.867
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.868
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.869
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.87
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.871
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.872
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.873
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.874
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.875
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.876
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8770000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.878
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.879
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.88
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8810000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.882
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.883
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.884
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8850000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.886
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.887
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.888
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8890000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.89
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.891
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.892
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8930000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.894
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.895
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.896
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.8970000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.898
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.899
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9010000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.902
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.903
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.904
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9050000000000002
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.906
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.907
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.908
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9090000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.91
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.911
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.912
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9130000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.914
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.915
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.916
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9170000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.918
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.919
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.92
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9210000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.922
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.923
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.924
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9250000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.926
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.927
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.928
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9290000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.93
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.931
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.932
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9330000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.934
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.935
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.936
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9370000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.938
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.939
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.94
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9410000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.942
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.943
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.944
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9450000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.946
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.947
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.948
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9490000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.95
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.951
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.952
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9530000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.954
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.955
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.956
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9570000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.958
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.959
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.96
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9610000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.962
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.963
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.964
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.9650000000000003
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.966
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.967
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.968
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.969
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.97
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.971
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.972
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.973
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.974
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.975
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.976
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.977
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.978
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.979
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.98
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.981
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.982
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.983
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.984
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.985
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.986
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.987
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.988
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.989
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.99
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.991
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.992
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.993
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.994
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.995
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.996
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.997
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.998
  move: b
  by:
  - 0.0
  - 0.0
- at: 3.999
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.001
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.002
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.003
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0040000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.006
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.007
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.008
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.009
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.01
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.011
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0120000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.013
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.014
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.015
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.016
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.017
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.018
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.019
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0200000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.021
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.022
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.023
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.024
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.025
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.026
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.027
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0280000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.029
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.03
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.031
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.032
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.033
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.034
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.035
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0360000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.037
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.038
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.039
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.04
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.041
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.042
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.043
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0440000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.045
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.046
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.047
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.048
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.049
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.05
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.051
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0520000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.053
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.054
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.055
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.056
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.057
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.058
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.059
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0600000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.061
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.062
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.063
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.064
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.065
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.066
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.067
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0680000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.069
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.07
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.071
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.072
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.073
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.074
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.075
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0760000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.077
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.078
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.079
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.08
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.081
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.082
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.083
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0840000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.085
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.086
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.087
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.088
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.089
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.09
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.091
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.0920000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.093
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.094
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.095
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.096
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.097
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.098
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.099
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.101
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.102
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.103
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.104
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.105
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.106
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.107
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.108
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.109
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.11
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.111
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.112
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.113
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.114
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.115
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.116
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.117
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.118
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.119
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.12
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.121
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.122
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.123
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.124
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.125
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.126
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.127
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.128
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1290000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.13
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.131
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.132
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.133
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.134
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.135
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.136
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1370000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.138
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.139
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.14
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.141
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.142
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.143
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.144
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1450000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.146
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.147
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.148
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.149
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.15
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.151
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.152
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1530000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.154
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.155
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.156
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.157
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.158
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.159
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.16
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1610000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.162
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.163
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.164
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.165
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.166
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.167
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.168
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1690000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.17
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.171
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.172
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.173
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.174
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.175
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.176
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1770000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.178
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.179
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.18
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.181
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.182
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.183
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.184
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1850000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.186
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.187
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.188
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.189
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.19
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.191
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.192
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.1930000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.194
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.195
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.196
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.197
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.198
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.199
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2010000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.202
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.203
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.204
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.205
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.206
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.207
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.208
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2090000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.21
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.211
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.212
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.213
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.214
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.215
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.216
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2170000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.218
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.219
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.22
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.221
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.222
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.223
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.224
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.225
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.226
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.227
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.228
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.229
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.23
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.231
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.232
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.233
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.234
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.235
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.236
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.237
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.238
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.239
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.24
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.241
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.242
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.243
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.244
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.245
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.246
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.247
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.248
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.249
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.25
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.251
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.252
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.253
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2540000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.255
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.256
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.257
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.258
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.259
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.26
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.261
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2620000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.263
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.264
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.265
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.266
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.267
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.268
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.269
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2700000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.271
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.272
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.273
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.274
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.275
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.276
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.277
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2780000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.279
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.28
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.281
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.282
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.283
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.284
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.285
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2860000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.287
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.288
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.289
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.29
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.291
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.292
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.293
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.2940000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.295
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.296
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.297
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.298
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.299
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.301
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3020000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.303
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.304
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.305
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.306
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.307
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.308
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.309
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3100000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.311
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.312
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.313
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.314
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.315
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.316
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.317
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3180000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.319
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.32
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.321
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.322
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.323
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.324
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.325
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3260000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.327
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.328
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.329
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.33
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.331
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.332
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.333
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3340000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.335
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.336
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.337
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.338
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.339
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.34
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.341
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3420000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.343
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.344
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.345
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.346
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.347
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.348
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.349
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3500000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.351
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.352
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.353
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.354
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.355
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.356
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.357
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.358
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.359
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.36
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.361
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.362
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.363
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.364
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.365
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.366
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.367
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.368
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.369
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.37
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.371
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.372
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.373
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.374
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.375
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.376
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.377
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.378
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3790000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.38
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.381
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.382
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.383
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.384
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.385
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.386
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3870000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.388
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.389
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.39
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.391
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.392
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.393
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.394
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.3950000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.396
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.397
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.398
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.399
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.401
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.402
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4030000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.404
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.405
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.406
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.407
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.408
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.409
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.41
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4110000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.412
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.413
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.414
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.415
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.416
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.417
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.418
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4190000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.42
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.421
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.422
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.423
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.424
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.425
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.426
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4270000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.428
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.429
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.43
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.431
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.432
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.433
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.434
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4350000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.436
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.437
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.438
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.439
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.44
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.441
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.442
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4430000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.444
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.445
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.446
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.447
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.448
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.449
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.45
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4510000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.452
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.453
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.454
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.455
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.456
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.457
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.458
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4590000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.46
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.461
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.462
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.463
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.464
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.465
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.466
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4670000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.468
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.469
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.47
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.471
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.472
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.473
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.474
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.4750000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.476
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.477
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.478
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.479
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.48
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.481
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.482
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.483
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.484
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.485
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.486
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.487
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.488
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.489
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.49
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.491
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.492
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.493
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.494
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.495
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.496
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.497
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.498
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.499
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.501
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.502
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.503
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5040000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.505
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.506
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.507
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.508
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.509
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.51
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.511
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5120000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.513
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.514
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.515
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.516
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.517
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.518
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.519
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5200000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.521
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.522
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.523
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.524
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.525
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.526
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.527
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5280000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.529
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.53
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.531
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.532
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.533
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.534
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.535
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5360000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.537
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.538
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.539
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.54
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.541
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.542
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.543
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5440000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.545
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.546
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.547
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.548
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.549
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.55
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.551
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5520000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.553
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.554
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.555
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.556
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.557
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.558
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.559
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5600000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.561
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.562
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.563
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.564
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.565
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.566
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.567
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5680000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.569
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.57
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.571
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.572
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.573
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.574
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.575
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5760000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.577
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.578
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.579
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.58
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.581
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.582
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.583
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5840000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.585
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.586
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.587
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.588
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.589
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.59
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.591
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.5920000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.593
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.594
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.595
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.596
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.597
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.598
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.599
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6000000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.601
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.602
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.603
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.604
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.605
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.606
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.607
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6080000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.609
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.61
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.611
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.612
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.613
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.614
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.615
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.616
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.617
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.618
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.619
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.62
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.621
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.622
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.623
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.624
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.625
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.626
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.627
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.628
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6290000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.63
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.631
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.632
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.633
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.634
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.635
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.636
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6370000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.638
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.639
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.64
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.641
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.642
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.643
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.644
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6450000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.646
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.647
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.648
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.649
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.65
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.651
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.652
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6530000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.654
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.655
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.656
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.657
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.658
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.659
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.66
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6610000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.662
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.663
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.664
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.665
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.666
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.667
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.668
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6690000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.67
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.671
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.672
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.673
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.674
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.675
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.676
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6770000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.678
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.679
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.68
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.681
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.682
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.683
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.684
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6850000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.686
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.687
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.688
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.689
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.69
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.691
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.692
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.6930000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.694
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.695
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.696
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.697
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.698
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.699
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7010000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.702
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.703
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.704
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.705
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.706
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.707
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.708
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7090000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.71
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.711
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.712
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.713
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.714
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.715
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.716
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7170000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.718
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.719
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.72
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.721
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.722
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.723
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.724
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7250000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.726
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.727
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.728
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.729
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.73
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.731
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.732
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7330000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.734
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.735
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.736
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.737
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.738
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.739
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.74
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.741
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.742
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.743
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.744
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.745
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.746
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.747
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.748
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.749
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.75
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.751
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.752
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.753
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7540000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.755
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.756
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.757
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.758
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.759
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.76
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.761
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7620000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.763
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.764
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.765
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.766
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.767
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.768
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.769
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7700000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.771
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.772
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.773
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.774
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.775
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.776
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.777
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7780000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.779
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.78
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.781
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.782
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.783
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.784
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.785
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7860000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.787
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.788
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.789
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.79
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.791
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.792
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.793
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.7940000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.795
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.796
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.797
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.798
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.799
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.801
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8020000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.803
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.804
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.805
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.806
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.807
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.808
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.809
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8100000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.811
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.812
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.813
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.814
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.815
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.816
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.817
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8180000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.819
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.82
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.821
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.822
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.823
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.824
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.825
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8260000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.827
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.828
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.829
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.83
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.831
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.832
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.833
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8340000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.835
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.836
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.837
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.838
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.839
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.84
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.841
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8420000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.843
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.844
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.845
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.846
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.847
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.848
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.849
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8500000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.851
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.852
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.853
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.854
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.855
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.856
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.857
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8580000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.859
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.86
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.861
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.862
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.863
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.864
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.865
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.866
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.867
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.868
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.869
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.87
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.871
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.872
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.873
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.874
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.875
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.876
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.877
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.878
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8790000000000004
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.88
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.881
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.882
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.883
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.884
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.885
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.886
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8870000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.888
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.889
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.89
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.891
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.892
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.893
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.894
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.8950000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.896
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.897
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.898
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.899
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.901
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.902
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9030000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.904
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.905
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.906
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.907
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.908
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.909
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.91
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9110000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.912
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.913
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.914
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.915
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.916
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.917
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.918
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9190000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.92
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.921
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.922
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.923
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.924
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.925
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.926
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9270000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.928
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.929
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.93
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.931
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.932
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.933
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.934
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9350000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.936
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.937
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.938
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.939
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.94
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.941
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.942
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9430000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.944
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.945
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.946
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.947
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.948
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.949
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.95
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9510000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.952
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.953
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.954
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.955
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.956
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.957
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.958
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9590000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.96
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.961
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.962
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.963
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.964
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.965
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.966
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9670000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.968
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.969
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.97
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.971
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.972
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.973
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.974
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9750000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.976
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.977
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.978
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.979
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.98
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.981
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.982
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9830000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.984
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.985
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.986
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.987
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.988
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.989
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.99
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.9910000000000005
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.992
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.993
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.994
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.995
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.996
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.997
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.998
  move: b
  by:
  - 0.0
  - 0.0
- at: 4.999
  move: b
  by:
  - 0.0
  - 0.0
