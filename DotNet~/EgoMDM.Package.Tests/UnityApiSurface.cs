using System;
using System.Collections.Generic;
using System.Reflection;
using System.Runtime.CompilerServices;

namespace EgoMDM.Package.Tests
{
    /// <summary>The API an assembly offers to the code compiled against it: public and protected, declared members.</summary>
    public static class UnityApiSurface
    {
        const BindingFlags Declared = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance |
                                      BindingFlags.Static | BindingFlags.DeclaredOnly;

        public static IEnumerable<MemberInfo> Of(IEnumerable<Type> types)
        {
            foreach (Type type in types)
            {
                if (!IsVisible(type)) continue;
                yield return type;
                foreach (MemberInfo m in type.GetMembers(Declared))
                    if (Counts(m)) yield return m;
            }
        }

        static bool IsVisible(Type t) => t.IsPublic || (t.IsNestedPublic && IsVisible(t.DeclaringType));

        static bool Counts(MemberInfo m)
        {
            if (m is Type) return false; // nested types come through the type list
            if (m.IsDefined(typeof(CompilerGeneratedAttribute), false)) return false;
            switch (m)
            {
                case FieldInfo f:
                    return !f.IsSpecialName && (f.IsPublic || f.IsFamily || f.IsFamilyOrAssembly);
                case ConstructorInfo c:
                    // Parameterless constructors are implicit in C# and absent from Unity's documentation.
                    return (c.IsPublic || c.IsFamily || c.IsFamilyOrAssembly) && !c.IsStatic && c.GetParameters().Length > 0;
                case MethodInfo mi:
                    // Accessors belong to their property or event, listed on their own.
                    return !mi.IsSpecialName && (mi.IsPublic || mi.IsFamily || mi.IsFamilyOrAssembly);
                case PropertyInfo p:
                    var acc = p.GetMethod ?? p.SetMethod;
                    return acc != null && (acc.IsPublic || acc.IsFamily || acc.IsFamilyOrAssembly);
                case EventInfo e:
                    var add = e.AddMethod;
                    return add != null && (add.IsPublic || add.IsFamily || add.IsFamilyOrAssembly);
                default:
                    return false;
            }
        }
    }
}
