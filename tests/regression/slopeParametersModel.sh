#!/bin/bash
# The slopeParameters tutorial, coarse: the points of the viscous, smoothing-length and period-ratio
# studies (slopeParametersStrength.sh has the strength studies and says what is checked).
studies="viscous smoothing periodRatio"
. "$(dirname "$0")/slopeParametersStrength.sh"
