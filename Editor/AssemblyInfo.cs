using System.Runtime.CompilerServices;

// The editor tools' EditMode tests reach the importer, the replay session and the baker's steps.
[assembly: InternalsVisibleTo("EgoMDM.Tests.Editor.Tools")]
