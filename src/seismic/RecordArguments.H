#pragma once
/*---------------------------------------------------------------------------*\
Description
    The command-line options the seismic utilities (motionInfo,
    responseSpectrum, newmark) share: which record and how to read it, and
    how to process it (seismic/RecordProcessing.H).
        -record FILE  -dt DT  -units g|SI  -name NAME (of the result files)
        -probe FILE -column N            (instead of -record: a probe history)
        -baseline ORDER  -baselineFit acceleration|velocity|displacement
        -taper S  -highpass HZ  -lowpass HZ  -filterOrder N  -causal highpass|lowpass|both
Usage
    ArgList args("motionInfo", "...", withRecordOptions({...own options...}, true, true));
    if (!args.parse(argc, argv)) return 0;
    const AccelerationRecord rec = recordFromArguments(args);
    const RecordProcessing p = processingFromArguments(args);
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "seismic/AccelerationRecord.H"
#include "seismic/RecordProcessing.H"

#include <vector>

namespace sgf {

/// `own` followed by the record options (with -probe/-column if `probes`) and, if `processing`,
/// the processing options.
std::vector<ArgList::Option> withRecordOptions(std::vector<ArgList::Option> own, bool probes, bool processing);

/// The record named by -record (or -probe and -column); an InputError when none is given.
AccelerationRecord recordFromArguments(const ArgList& args);

/// The processing the options ask for (none by default).
RecordProcessing processingFromArguments(const ArgList& args);

} // namespace sgf
