using System.Runtime.CompilerServices;

// The core's plumbing (resampling, diffusion, decoding, IK, session-format internals) is internal: a package user
// works with BodyTracker, its settings and results, the device and session types, BvhWriter and the metrics.
// The package's own assemblies see the plumbing: the Unity layer, the editor code and their tests as Unity names
// them (asmdef names), and the .NET projects in DotNet~ by their assembly names.
[assembly: InternalsVisibleTo("EgoMDM")]
[assembly: InternalsVisibleTo("EgoMDM.Editor")]
[assembly: InternalsVisibleTo("EgoMDM.Tests.Editor")]
[assembly: InternalsVisibleTo("EgoMDM.Tests.Editor.Tools")]
[assembly: InternalsVisibleTo("EgoMDM.Tests.Runtime")]
[assembly: InternalsVisibleTo("EgoMDM.Tests")]
[assembly: InternalsVisibleTo("EgoMDM.Runtime.Tests")]
[assembly: InternalsVisibleTo("EgoMDM.Onnx")]
[assembly: InternalsVisibleTo("egomdm")]
[assembly: InternalsVisibleTo("EgoMDM.Benchmarks")]
